// What every `ffl` command shares: the exit statuses of DESIGN.md section 5, the usage-error
// message, and loading a script with its diagnostics printed.
#pragma once

#include <iostream>
#include <optional>
#include <string>

#include "ffl/script.h"

namespace ffl::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitOutside = 1;  // a comparison outside its tolerance
inline constexpr int kExitUsage = 2;    // bad usage or input
inline constexpr int kExitGlError = 3;  // a GL error with --strict

inline int usage_error(const std::string& message) {
  std::cerr << "ffl: " << message << "\n(run 'ffl help' for usage)\n";
  return kExitUsage;
}

// Parses the script, printing its notes and any error (FILE:LINE:COL) to stderr.
inline std::optional<Script> load_or_report(const std::string& path) {
  ParseResult parsed = load_script(path);
  for (const Diagnostic& n : parsed.notes) std::cerr << n.format() << "\n";
  if (parsed.error) {
    std::cerr << parsed.error->format() << "\n";
    return std::nullopt;
  }
  return std::move(parsed.script);
}

// Selects the frames to draw (--frame N, --frames A-B). A range past the script's last frame is
// a usage error; with no range, a script of several frames draws them all, and a note says so.
inline bool select_frames(Script& script, const std::optional<FrameRange>& range) {
  const int frames = frame_count(script);
  if (!range) {
    if (frames > 1)
      std::cerr << script.file << ": note: " << frames << " frames (split at buffer swaps), all drawn; --frame N picks one\n";
    return true;
  }
  if (range->first >= frames) {
    std::cerr << "ffl: " << script.file << " has " << frames << " frame" << (frames == 1 ? "" : "s")
              << " (0-" << frames - 1 << "); frame " << range->first << " does not exist\n";
    return false;
  }
  script.frames = *range;
  return true;
}

}  // namespace ffl::cli
