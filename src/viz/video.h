// porca replay --video: the replay page (replay.h) rendered frame by frame in headless Chromium
// (its #video option draws every 1/fps s of the trial with the time and each run's speed, action
// and contacts) and encoded by ffmpeg: MP4 (H.264) or GIF, by the output's extension. Both
// programs are Debian packages (chromium, ffmpeg; scripts/install-deps.sh).
#pragma once

#include <string>

namespace porca::viz {

struct VideoOptions {
  double fps = 10.0;  ///< Frames per simulated second, in [1, 30].
  bool force = false;
};

/// Writes `page` (replay_html's) as a video to `out` (.mp4 or .gif), atomically. InputError when
/// the extension, the frame rate, Chromium or ffmpeg is missing or fails (naming which).
/// Returns the number of frames.
int write_video(const std::string& page, const std::string& out, const VideoOptions& options);

}  // namespace porca::viz
