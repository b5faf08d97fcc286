// What the command-line tools (nonobtuse-mesh, nonobtuse-check,
// nonobtuse-adapt) share when reading their options: the value after a flag,
// and integers read strictly (the whole word, within bounds), each failure an
// Error naming the flag.
#ifndef NONOBTUSE_EXAMPLES_COMMAND_LINE_H
#define NONOBTUSE_EXAMPLES_COMMAND_LINE_H

#include <nonobtuse/Errors.h>

#include <cstdlib>
#include <string>

namespace nonobtuse_cli {

/// The word after flag argv[i] (i moves to it), or an Error if there is none.
inline const char* option_value(int argc, char** argv, int& i) {
  if (i + 1 >= argc) throw nonobtuse::Error(std::string(argv[i]) + " needs a value");
  return argv[++i];
}

/// The integer v, all of it, in [lo, 1000000]; lo >= 0 asks for a non-negative one.
inline int parse_int(const std::string& flag, const char* v, long lo = -1000000) {
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  if (end == v || *end != '\0' || x < lo || x > 1000000)
    throw nonobtuse::Error(flag + (lo >= 0 ? " expects a non-negative integer" : " expects an integer") + ", got '" +
                           v + "'");
  return int(x);
}

}  // namespace nonobtuse_cli

#endif
