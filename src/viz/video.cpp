#include "viz/video.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/input_file.h"
#include "core/output_file.h"
#include "core/text_format.h"

namespace porca::viz {

namespace fs = std::filesystem;

namespace {

/// A directory of our own under the system's temporary directory, removed when done.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "porca-video-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw InputError("porca replay --video: cannot create a temporary directory");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs `command` (a shell line), its stdout to `stdout_file`, stderr to `stderr_file`; the exit status.
int run(const std::string& command, const fs::path& stdout_file, const fs::path& stderr_file) {
  const std::string line = command + " >" + quoted(stdout_file.string()) + " 2>" + quoted(stderr_file.string());
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string find_program(const std::vector<std::string>& names, const std::string& package) {
  for (const auto& n : names) {
    for (const char* dir : {"/usr/bin/", "/usr/local/bin/", "/bin/"}) {
      const fs::path p = fs::path(dir) / n;
      std::error_code ec;
      if (fs::exists(p, ec)) return p.string();
    }
  }
  throw InputError("porca replay --video: needs " + names.front() + " (Debian package " + package +
                   "; scripts/install-deps.sh installs it)");
}

int b64(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

std::string decode_base64(std::string_view text) {
  std::string out;
  out.reserve(text.size() * 3 / 4);
  int bits = 0, value = 0;
  for (const char c : text) {
    const int v = b64(c);
    if (v < 0) continue;  // '=' padding, line breaks
    value = (value << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xff);
    }
  }
  return out;
}

/// The frames the page wrote into <pre id="frames">, one PNG per data URL.
std::vector<std::string> frames_of(const std::string& dom) {
  const std::string open = "<pre id=\"frames\" hidden=\"\">";
  std::size_t at = dom.find(open);
  if (at == std::string::npos) return {};
  at += open.size();
  const std::size_t end = dom.find("</pre>", at);
  std::vector<std::string> frames;
  const std::string prefix = "data:image/png;base64,";
  std::size_t pos = at;
  while ((pos = dom.find(prefix, pos)) != std::string::npos && pos < end) {
    pos += prefix.size();
    std::size_t stop = dom.find_first_of("\n<", pos);
    frames.push_back(decode_base64(std::string_view(dom).substr(pos, stop - pos)));
    pos = stop;
  }
  return frames;
}

}  // namespace

int write_video(const std::string& page, const std::string& out, const VideoOptions& o) {
  const std::string ext = fs::path(out).extension().string();
  if (ext != ".mp4" && ext != ".gif") throw InputError("--video " + out + ": expected a .mp4 or .gif file");
  if (!(o.fps >= 1 && o.fps <= 30)) throw InputError("--fps " + format_double(o.fps) + ": expected frames per second in [1, 30]");
  prepare_output_file(out, o.force, "--video");
  const std::string chromium = find_program({"chromium", "chromium-browser", "google-chrome"}, "chromium");
  const std::string ffmpeg = find_program({"ffmpeg"}, "ffmpeg");
  const ScratchDir dir;
  const fs::path html = dir.path() / "replay.html";
  write_file_atomically(html.string(), page);
  // One browser for every frame: the page draws them all at load (#video=FPS) and the DOM dump
  // carries them out. The window only sets the scenes' size (the page fits them to it).
  const std::string url = "file://" + html.string() + "#video=" + format_double(o.fps) + "&intentions=1";
  const fs::path dom = dir.path() / "dom.html", log = dir.path() / "chromium.log";
  const int browser = run(quoted(chromium) + " --headless=new --no-sandbox --disable-gpu --hide-scrollbars "
                          "--window-size=1280,900 --virtual-time-budget=600000 --dump-dom " + quoted(url),
                          dom, log);
  const auto frames = frames_of(read_input_file(dom.string(), std::size_t{8} << 30, "chromium's page dump"));
  if (browser != 0 || frames.empty()) {
    throw InputError("porca replay --video: chromium drew no frames (exit " + std::to_string(browser) + "; its log: " +
                     log.string() + ")");
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.png", i);
    std::ofstream(dir.path() / name, std::ios::binary) << frames[i];
  }
  // Encode into the scratch directory, then move into place without replacing unasked.
  const fs::path encoded = dir.path() / ("video" + ext);
  const std::string input = "-framerate " + format_double(o.fps) + " -i " + quoted((dir.path() / "frame_%06d.png").string());
  const std::string codec = ext == ".mp4"
                                ? "-c:v libx264 -pix_fmt yuv420p -crf 20 -movflags +faststart"
                                : "-vf 'split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=none' -loop 0";
  const fs::path flog = dir.path() / "ffmpeg.log";
  const int encoder = run(quoted(ffmpeg) + " -y -loglevel error " + input + " " + codec + " " + quoted(encoded.string()),
                          dir.path() / "ffmpeg.out", flog);
  std::error_code ec;
  if (encoder != 0 || !fs::is_regular_file(encoded, ec)) {
    std::ifstream in(flog);
    std::string first;
    std::getline(in, first);
    throw InputError("porca replay --video: ffmpeg failed (exit " + std::to_string(encoder) + "): " + first);
  }
  write_file_atomically(out, read_input_file(encoded.string(), std::size_t{8} << 30, "the encoded video"),
                        o.force ? Replace::kAllowed : Replace::kNever);
  return static_cast<int>(frames.size());
}

}  // namespace porca::viz
