#pragma once
// A flag's value, for the Linux programs' flag parsers: the word after the flag, a file name
// (never empty), or a number (the whole text must be a finite number); otherwise the
// program's own usage error names the flag and the text.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace twip::platform {

// args[i] is a flag: its value is args[i + 1], and i moves onto it; else "FLAG: needs a value".
template <typename UsageError>
const std::string& flag_value(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw UsageError(args[i] + ": needs a value");
  return args[++i];
}

// flag_value naming a file: an empty name is a mistake (an unset shell variable), not "no file".
template <typename UsageError>
const std::string& flag_file(const std::vector<std::string>& args, std::size_t& i) {
  const std::string& flag = args[i];
  const std::string& v = flag_value<UsageError>(args, i);
  if (v.empty()) throw UsageError(flag + ": needs a file name, got an empty one");
  return v;
}

template <typename UsageError>
double flag_number(const std::string& flag, const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(v))
    throw UsageError(flag + ": '" + text + "' is not a number");
  return v;
}

// A whole number in [lo, hi], else "FLAG: expected a whole number LO..HI".
template <typename UsageError>
uint32_t flag_whole(const std::string& flag, const std::string& text, double lo, double hi) {
  const double v = flag_number<UsageError>(flag, text);
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    throw UsageError(flag + ": expected a whole number " + std::to_string(static_cast<long long>(lo)) + ".." +
                     std::to_string(static_cast<long long>(hi)));
  return static_cast<uint32_t>(v);
}

// A duration in seconds > 0, else "FLAG: expected seconds > 0".
template <typename UsageError>
double flag_seconds(const std::string& flag, const std::string& text) {
  const double s = flag_number<UsageError>(flag, text);
  if (!(s > 0.0)) throw UsageError(flag + ": expected seconds > 0");
  return s;
}

}  // namespace twip::platform
