// Script stage: the call-script parser (DESIGN.md section 4). C syntax and `apitrace dump`
// lines; every syntax error carries FILE:LINE:COL.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>

#include "ffl/script.h"

namespace ffl {

std::string Diagnostic::format() const {
  const char* kind = severity == Severity::Error ? "error" : severity == Severity::Warning ? "warning" : "note";
  // Line 0: about the file as a whole (it cannot be read, it is too large).
  std::string out = file;
  if (where.line > 0) out += ":" + std::to_string(where.line);
  if (where.line > 0 && has_column) out += ":" + std::to_string(where.column);
  return out + ": " + kind + ": " + message;
}

namespace {

struct Token {
  enum class Kind { Ident, Number, String, Punct, End } kind = Kind::End;
  std::string text;
  double number = 0;
  SourceLocation where;
  bool starts_line = false;  // first token on its line (for apitrace call numbers)
};

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  // Returns false and sets `error` on a malformed token.
  bool next(Token& t, std::string& error) {
    bool new_line = at_line_start_;
    const std::optional<SourceLocation> open_comment = skip_space_and_comments(new_line);
    t = Token{};
    t.where = {line_, column()};
    if (open_comment) {
      t.where = *open_comment;
      error = "unterminated /* comment";
      return false;
    }
    t.starts_line = new_line;
    at_line_start_ = false;
    if (pos_ >= text_.size()) return true;
    const char c = text_[pos_];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const size_t start = pos_;
      while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
      t.kind = Token::Kind::Ident;
      t.text = std::string(text_.substr(start, pos_ - start));
      return true;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && pos_ + 1 < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])))) {
      return lex_number(t, error);
    }
    if (c == '"') {
      const size_t start = pos_++;
      while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') pos_ += text_[pos_] == '\\' ? 2 : 1;
      if (pos_ >= text_.size() || text_[pos_] != '"') {
        error = "unterminated string";
        return false;
      }
      ++pos_;
      t.kind = Token::Kind::String;
      t.text = std::string(text_.substr(start, pos_ - start));
      return true;
    }
    if (std::string_view("(){},;=|-+&*[]:.").find(c) != std::string_view::npos) {
      ++pos_;
      t.kind = Token::Kind::Punct;
      t.text = std::string(1, c);
      return true;
    }
    error = "unexpected character '" + std::string(1, c) + "'";
    return false;
  }

 private:
  int column() const { return static_cast<int>(pos_ - line_start_) + 1; }

  void newline() {
    ++line_;
    line_start_ = pos_ + 1;
  }

  // Returns where a /* comment began when the text ends inside it.
  std::optional<SourceLocation> skip_space_and_comments(bool& new_line) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        newline();
        ++pos_;
        new_line = true;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else if (c == '#' && only_blanks_before()) {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (text_.substr(pos_, 2) == "//") {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (text_.substr(pos_, 2) == "/*") {
        const SourceLocation start{line_, column()};
        pos_ += 2;
        while (pos_ < text_.size() && text_.substr(pos_, 2) != "*/") {
          if (text_[pos_] == '\n') newline();
          ++pos_;
        }
        if (pos_ >= text_.size()) return start;
        pos_ += 2;
      } else {
        return std::nullopt;
      }
    }
    return std::nullopt;
  }

  bool only_blanks_before() const {
    for (size_t i = line_start_; i < pos_; ++i)
      if (!std::isspace(static_cast<unsigned char>(text_[i]))) return false;
    return true;
  }

  bool lex_number(Token& t, std::string& error) {
    const size_t start = pos_;
    std::string literal;
    if (text_.substr(pos_, 2) == "0x" || text_.substr(pos_, 2) == "0X") {
      pos_ += 2;
      while (pos_ < text_.size() && std::isxdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      literal = std::string(text_.substr(start, pos_ - start));
      t.number = static_cast<double>(std::strtoull(literal.c_str(), nullptr, 16));
    } else {
      while (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
        size_t p = pos_ + 1;
        if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
        if (p < text_.size() && std::isdigit(static_cast<unsigned char>(text_[p]))) {
          pos_ = p;
          while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
        }
      }
      literal = std::string(text_.substr(start, pos_ - start));
      char* end = nullptr;
      t.number = std::strtod(literal.c_str(), &end);
      if (end != literal.c_str() + literal.size()) {
        error = "malformed number '" + literal + "'";
        return false;
      }
    }
    while (pos_ < text_.size() && std::string_view("fFlLuU").find(text_[pos_]) != std::string_view::npos) ++pos_;
    if (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
      error = "malformed number '" + std::string(text_.substr(start, pos_ - start + 1)) + "'";
      return false;
    }
    t.kind = Token::Kind::Number;
    t.text = std::string(text_.substr(start, pos_ - start));
    return true;
  }

  std::string_view text_;
  size_t pos_ = 0;
  size_t line_start_ = 0;
  int line_ = 1;
  bool at_line_start_ = true;
};

// C type names that may appear in casts such as (GLfloat)0.5.
bool is_type_name(const std::string& s) {
  static const char* const kTypes[] = {"GLfloat", "GLdouble", "GLint", "GLuint", "GLenum", "GLshort", "GLbyte",
                                       "GLubyte", "GLboolean", "GLsizei", "GLclampf", "GLclampd", "float",
                                       "double", "int", "unsigned", "short", "char", "long", "const"};
  for (const char* t : kTypes)
    if (s == t) return true;
  return false;
}

class Parser {
 public:
  Parser(std::string_view text, std::string file) : lexer_(text), file_(std::move(file)) {}

  ParseResult run() {
    ParseResult result;
    result.script.file = file_;
    if (!advance()) return fail(result);
    while (tok_.kind != Token::Kind::End) {
      if (is_punct(";")) {
        if (!advance()) return fail(result);
        continue;
      }
      // apitrace dump: "123 glLightfv(...)": a leading call number.
      if (tok_.kind == Token::Kind::Number && tok_.starts_line && call_follows_on_line()) {
        result.script.from_trace = true;
        if (!advance()) return fail(result);
        continue;
      }
      if (tok_.kind != Token::Kind::Ident) {
        error_at(tok_.where, "expected a GL call, found '" + describe(tok_) + "'");
        return fail(result);
      }
      ScriptCall call;
      call.name = tok_.text;
      call.where = tok_.where;
      if (!advance()) return fail(result);
      if (!expect("(")) return fail(result);
      const bool supported = is_supported_call(call.name);
      if (is_frame_end(call.name)) {  // a frame boundary; its display and surface do not matter
        if (!skip_balanced()) return fail(result);
        result.script.calls.push_back(std::move(call));
      } else if (supported) {
        if (!parse_args(call)) return fail(result);
        result.script.calls.push_back(std::move(call));
      } else {
        if (!skip_balanced()) return fail(result);
        result.notes.push_back(skipped(call));
      }
      // apitrace dump: "glGetError() = GL_NO_ERROR": the result runs to the end of the line.
      if (is_punct("=")) {
        const int line = tok_.where.line;
        while (tok_.kind != Token::Kind::End && tok_.where.line == line)
          if (!advance()) return fail(result);
      }
    }
    return result;
  }

 private:
  // What a skipped call costs: calls that draw or feed drawing lose vertices, which is a warning;
  // the others (textures, fog, blending, buffers, queries) change neither lighting nor geometry.
  Diagnostic skipped(const ScriptCall& call) const {
    static constexpr std::string_view kDrawing[] = {
        "glMultiDrawElements", "glEval", "glMap1", "glMap2", "glMapGrid", "glRect", "glVertexAttrib",
        "glBindBuffer", "glBufferData", "glBufferSubData", "glutSolid", "glutWire", "glu"};
    for (std::string_view prefix : kDrawing)
      if (call.name.compare(0, prefix.size(), prefix) == 0)
        return Diagnostic{Diagnostic::Severity::Warning, file_, call.where, false,
                          "not replayed: " + call.name + " draws or feeds geometry that call scripts do not model, so its vertices are missing"};
    return Diagnostic{Diagnostic::Severity::Note, file_, call.where, false,
                      "skipped " + call.name + ": it does not affect lighting or geometry"};
  }

  ParseResult& fail(ParseResult& r) {
    r.error = error_;
    r.script.calls.clear();
    return r;
  }

  bool advance() {
    std::string message;
    if (lexer_.next(tok_, message)) return true;
    error_at(tok_.where, message);
    return false;
  }

  bool is_punct(const char* p) const { return tok_.kind == Token::Kind::Punct && tok_.text == p; }

  static std::string describe(const Token& t) { return t.kind == Token::Kind::End ? "end of file" : t.text; }

  void error_at(SourceLocation where, std::string message) {
    error_ = Diagnostic{Diagnostic::Severity::Error, file_, where, true, std::move(message)};
  }

  bool expect(const char* p) {
    if (!is_punct(p)) {
      error_at(tok_.where, "expected '" + std::string(p) + "', found '" + describe(tok_) + "'");
      return false;
    }
    return advance();
  }

  bool skip_balanced() {
    int depth = 1;
    while (depth > 0) {
      if (tok_.kind == Token::Kind::End) {
        error_at(tok_.where, "unterminated argument list");
        return false;
      }
      if (is_punct("(")) ++depth;
      if (is_punct(")")) --depth;
      if (!advance()) return false;
    }
    return true;
  }

  bool parse_args(ScriptCall& call) {
    if (is_punct(")")) return advance();
    while (true) {
      ScriptArg arg;
      arg.where = tok_.where;
      // apitrace dump names each argument: "pname = GL_POSITION".
      if (tok_.kind == Token::Kind::Ident && peek_is_assignment()) {
        if (!advance() || !advance()) return false;
        arg.where = tok_.where;
      }
      if (!parse_value(arg)) return false;
      call.args.push_back(std::move(arg));
      if (is_punct(",")) {
        if (!advance()) return false;
        continue;
      }
      return expect(")");
    }
  }

  // An identifier on the same line after the current token (apitrace's "123 glFoo(...)").
  bool call_follows_on_line() {
    Lexer copy = lexer_;
    Token next;
    std::string ignored;
    return copy.next(next, ignored) && next.kind == Token::Kind::Ident && !next.starts_line;
  }

  // An identifier followed by '=' (apitrace's "name = value"). One token of lookahead is enough
  // because the lexer is cheap to copy.
  bool peek_is_assignment() {
    Lexer copy = lexer_;
    Token next;
    std::string ignored;
    return copy.next(next, ignored) && next.kind == Token::Kind::Punct && next.text == "=";
  }

  bool parse_value(ScriptArg& arg) {
    if (is_punct("&")) {  // apitrace prints a pointer to one value as &value
      if (!advance()) return false;
      arg.is_array = true;
    }
    if (tok_.kind == Token::Kind::Ident && tok_.text == "blob") return parse_blob(arg);
    if (is_punct("{")) {
      arg.is_array = true;
      return parse_array(arg.values);
    }
    double v = 0;
    if (!parse_scalar(v)) return false;
    arg.values.push_back(v);
    return true;
  }

  // apitrace's blob(N) carries a size only; `apitrace dump --blobs` writes blob("FILE") with the
  // bytes in FILE, found beside the script or in the working directory.
  bool parse_blob(ScriptArg& arg) {
    const SourceLocation where = tok_.where;
    if (!advance() || !expect("(")) return false;
    if (tok_.kind != Token::Kind::String) {
      error_at(where, "blob(...) without its bytes: dump the trace with `apitrace dump --blobs` to keep them");
      return false;
    }
    std::string name = tok_.text;
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
    const std::filesystem::path beside = std::filesystem::path(file_).parent_path() / name;
    std::error_code ec;
    const std::filesystem::path path = std::filesystem::is_regular_file(beside, ec) ? beside : std::filesystem::path(name);
    constexpr std::uintmax_t kMaxBlobBytes = std::uintmax_t(16) << 20;
    const std::uintmax_t size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
    std::ifstream in(path, std::ios::binary);
    if (ec || !in || size > kMaxBlobBytes) {
      error_at(tok_.where, size > kMaxBlobBytes ? "blob file " + name + " is larger than 16 MiB"
                                                : "cannot read blob file " + name + " (beside the script or in the working directory)");
      return false;
    }
    std::string bytes(static_cast<size_t>(size), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    for (char c : bytes) arg.values.push_back(static_cast<unsigned char>(c));
    arg.is_array = arg.is_blob = true;
    return advance() && expect(")");
  }

  // Arrays nest and casts chain by recursion; a bound keeps hostile input off the stack's end.
  struct NestingGuard {
    int& depth;
    explicit NestingGuard(int& d) : depth(d) { ++depth; }
    ~NestingGuard() { --depth; }
  };
  bool too_deep(const char* what) {
    if (nesting_ <= kMaxNesting) return false;
    error_at(tok_.where, std::string(what) + " nested deeper than " + std::to_string(kMaxNesting) + " levels");
    return true;
  }

  bool parse_array(std::vector<double>& out) {
    const NestingGuard guard(nesting_);
    if (too_deep("'{' arrays")) return false;
    if (!expect("{")) return false;
    while (!is_punct("}")) {
      if (is_punct("{")) {  // nested initialisers flatten, as a C 2D array would
        if (!parse_array(out)) return false;
      } else {
        double v = 0;
        if (!parse_scalar(v)) return false;
        out.push_back(v);
      }
      if (is_punct(",")) {
        if (!advance()) return false;
      } else if (!is_punct("}")) {
        error_at(tok_.where, "expected ',' or '}', found '" + describe(tok_) + "'");
        return false;
      }
    }
    return advance();
  }

  // term { '|' term }: enum bit masks such as GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT.
  bool parse_scalar(double& out) {
    if (!parse_term(out)) return false;
    while (is_punct("|")) {
      const SourceLocation where = tok_.where;
      if (!advance()) return false;
      double rhs = 0;
      if (!parse_term(rhs)) return false;
      if (out < 0 || rhs < 0 || out != std::floor(out) || rhs != std::floor(rhs)) {
        error_at(where, "'|' needs non-negative integers");
        return false;
      }
      out = static_cast<double>(static_cast<unsigned long long>(out) | static_cast<unsigned long long>(rhs));
    }
    return true;
  }

  bool parse_term(double& out) {
    double sign = 1;
    while (is_punct("-") || is_punct("+")) {
      if (tok_.text == "-") sign = -sign;
      if (!advance()) return false;
    }
    // A C cast: (GLfloat) 0.5
    if (is_punct("(")) {
      const NestingGuard guard(nesting_);
      if (too_deep("casts")) return false;
      if (!advance()) return false;
      if (tok_.kind != Token::Kind::Ident || !is_type_name(tok_.text)) {
        error_at(tok_.where, "expected a value, found '('");
        return false;
      }
      while (tok_.kind == Token::Kind::Ident && is_type_name(tok_.text))
        if (!advance()) return false;
      if (!expect(")")) return false;
      if (!parse_term(out)) return false;
      out *= sign;
      return true;
    }
    if (tok_.kind == Token::Kind::Number) {
      out = sign * tok_.number;
      return advance();
    }
    if (tok_.kind == Token::Kind::Ident) {
      const std::string& name = tok_.text;
      if (name == "NAN" || name == "nan") {
        out = std::numeric_limits<double>::quiet_NaN();
      } else if (name == "INFINITY" || name == "inf" || name == "HUGE_VAL") {
        out = sign * std::numeric_limits<double>::infinity();
      } else if (name == "true") {
        out = 1;
      } else if (name == "false" || name == "NULL") {
        out = 0;
      } else if (auto e = enum_from_name(name)) {
        out = sign * static_cast<double>(*e);
      } else {
        error_at(tok_.where, "unknown identifier '" + name +
                                 "' (scripts take literal values: write arrays as {...} and enums by their GL_ name)");
        return false;
      }
      return advance();
    }
    error_at(tok_.where, "expected a value, found '" + describe(tok_) + "'");
    return false;
  }

  static constexpr int kMaxNesting = 256;
  Lexer lexer_;
  std::string file_;
  Token tok_;
  Diagnostic error_;
  int nesting_ = 0;
};

}  // namespace

ParseResult parse_script(std::string_view text, std::string file_name) {
  if (text.size() > kMaxScriptBytes) {
    ParseResult r;
    r.script.file = file_name;
    r.error = Diagnostic{Diagnostic::Severity::Error, file_name, {0, 0}, false, "script exceeds 64 MiB"};
    return r;
  }
  return Parser(text, std::move(file_name)).run();
}

ParseResult load_script(const std::string& path) {
  auto fail = [&](std::string message) {
    ParseResult r;
    r.script.file = path;
    r.error = Diagnostic{Diagnostic::Severity::Error, path, {0, 0}, false, std::move(message)};
    return r;
  };
  // A pipe or device is read as it comes (its size is not known ahead); a directory is refused.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec) return fail("cannot read it: " + ec.message());
  if (std::filesystem::is_directory(status)) return fail("is a directory, not a script");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return fail(std::string("cannot open it: ") + std::strerror(errno));
  // A script is parsed whole; refuse one too large to hold rather than exhaust memory.
  const std::streamoff size = in.tellg();
  if (size > static_cast<std::streamoff>(kMaxScriptBytes))
    return fail("script is " + std::to_string(size) + " bytes; the limit is " + std::to_string(kMaxScriptBytes) +
                " (64 MiB)");
  in.seekg(0);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_script(buffer.str(), path);
}

}  // namespace ffl
