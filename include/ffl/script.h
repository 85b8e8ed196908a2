// Script stage: call scripts (*.glc, DESIGN.md section 4). A script is parsed once into calls
// with source locations, then replayed into any GlApi: ffl's Context or a real GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ffl/display_lists.h"
#include "ffl/gl_api.h"

namespace ffl {

struct SourceLocation {
  int line = 0;
  int column = 0;
};

struct Diagnostic {
  enum class Severity { Error, Warning, Note };
  Severity severity = Severity::Error;
  std::string file;
  SourceLocation where;
  bool has_column = true;  // GL-error warnings name the line only (DESIGN.md section 4)
  std::string message;

  // "FILE:LINE:COL: error: ..." or "FILE:LINE: warning: ..."
  std::string format() const;
};

struct ScriptArg {
  std::vector<double> values;  // one value for a scalar; the elements of a {...} array
  bool is_array = false;
  // The bytes of an apitrace blob, blob("FILE") as `apitrace dump --blobs` writes it: raw
  // memory, one value per byte (is_array is set too).
  bool is_blob = false;
  SourceLocation where;
};

struct ScriptCall {
  std::string name;  // as written: "glLightfv"
  std::vector<ScriptArg> args;
  SourceLocation where;
};

// Frames are split at each buffer swap (glXSwapBuffers, eglSwapBuffers, wglSwapBuffers,
// glutSwapBuffers): frame 0 is everything before the first, as apitrace numbers them.
struct FrameRange {
  int first = 0;
  int last = std::numeric_limits<int>::max();
  bool contains(int frame) const { return frame >= first && frame <= last; }
};

struct Script {
  std::string file;
  std::vector<ScriptCall> calls;
  // The frames whose vertices are drawn; every state call of every frame is still replayed, so
  // a later frame sees the state (and the display lists) that earlier ones left.
  FrameRange frames;
  // An apitrace dump (its calls are numbered): a real program's calls, replayed from GL's
  // initial state. A hand-written script starts with GL_DEPTH_TEST enabled instead.
  bool from_trace = false;
};

struct ParseResult {
  Script script;
  std::vector<Diagnostic> notes;   // skipped calls
  std::optional<Diagnostic> error; // the first syntax error; the script is unusable then
};

// Scripts are held whole in memory; larger ones are refused with an error.
inline constexpr std::size_t kMaxScriptBytes = std::size_t(64) << 20;

ParseResult parse_script(std::string_view text, std::string file_name);
// Reads and parses a file; an unreadable file is reported as an error at line 0.
ParseResult load_script(const std::string& path);

struct ReplayResult {
  std::vector<Diagnostic> warnings;  // one per call that GL rejected, "GL_INVALID_VALUE in glLightf"
  std::optional<Diagnostic> error;   // malformed arguments (too few array values): replay stopped
};

// Issues every call to `api`, expanding GLU and GLUT helpers into core calls, and checks
// api.GetError() after each call.
struct ReplayOptions {
  // Convert signed integer normal arrays as Mesa does (docs/MESA_DIFFERENCES.md, case 7); the
  // Context's own departures are Context::set_match_mesa's.
  bool match_mesa = false;
  // Recorded calls one outermost glCallList may run (DisplayListApi::set_executed_call_limit).
  std::uint64_t list_call_limit = DisplayListApi::kMaxExecutedCalls;
};
ReplayResult replay(const Script& script, GlApi& api, const ReplayOptions& options = {});

// True when `name` is a call that replay() understands.
bool is_supported_call(std::string_view name);
// True for the buffer swaps that end a frame.
bool is_frame_end(std::string_view name);
// The number of frames in the script: one more than its buffer swaps, less a trailing empty one.
int frame_count(const Script& script);
// Parses "N" or "A-B" (0-based, inclusive) as --frame and --frames take it; nullopt if malformed.
std::optional<FrameRange> parse_frame_range(std::string_view text);

}  // namespace ffl
