// Small text helpers for our file formats: exact number parsing and shortest round-trip output.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace porca {

/// Parses the whole of `text` (surrounding blanks allowed) as a finite double.
std::optional<double> parse_double(std::string_view text);
/// Parses the whole of `text` (surrounding blanks allowed) as an integer.
std::optional<long long> parse_integer(std::string_view text);
/// The shortest decimal text that reads back as exactly `x` ("0" for -0, "nan" when unprintable).
std::string format_double(double x);
/// format_double(x) appended to `out`, without a temporary string (for long outputs: traces).
void append_double(std::string& out, double x);
/// Splits a CSV line on commas (no quoting: our files hold numbers and names only) and trims
/// blanks and a trailing carriage return from each field.
std::vector<std::string_view> split_csv_line(std::string_view line);
std::string_view trim(std::string_view text);
/// True when `text` is well-formed UTF-8 (paths and names go into JSON files, which must be).
bool valid_utf8(std::string_view text);
/// Throws InputError "`what` TEXT: not valid UTF-8 ..." unless valid_utf8(text).
void require_utf8(std::string_view text, const std::string& what);

}  // namespace porca
