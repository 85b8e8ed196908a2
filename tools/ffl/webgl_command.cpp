// `ffl webgl`: a self-contained page (no network) that draws a call script in the browser with
// WebGL2, lit by ffl's WebAssembly build (lib/web/): the module, the page's drawer and the
// script in one DIR/index.html.
#include "webgl_command.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "cli.h"
#include "web_page.h"  // kWebPageJs: lib/web/page.js, generated at build time

namespace ffl {
namespace {

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned a = static_cast<unsigned char>(bytes[i]);
    const unsigned b = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const unsigned c = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const unsigned n = a << 16 | b << 8 | c;
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

bool read_file(const std::filesystem::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return static_cast<bool>(in) || in.eof();
}

// A JSON string's contents; the file name also stays clear of "</" inside the page's <script>.
std::string json_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string html_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// The WebAssembly module: --module, else $FFL_WEB_MODULE, else where `make install` puts it
// beside this executable, else the build tree's (./run web builds it into build-web/).
std::filesystem::path find_module(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("FFL_WEB_MODULE"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = self.parent_path().parent_path() / "share" / "ffl" / "ffl_web.js";
    if (std::filesystem::exists(installed)) return installed;
  }
  return FFL_WEB_MODULE_DEFAULT;
}

// The blob files an apitrace dump names (blob("FILE"), `apitrace dump --blobs`), read as the
// parser reads them (beside the script, or in the working directory), as a JSON object of
// base64 strings. Returns false with `error` set when one cannot be read.
bool blobs_json(const std::string& script, const std::filesystem::path& script_path, std::string& out, std::string& error) {
  // A browser loads a page of some tens of MiB; past this a page would not open.
  constexpr size_t kMaxBlobBytes = size_t(48) << 20;
  size_t total = 0;
  out = "{";
  std::set<std::string> seen;
  for (size_t at = script.find("blob(\""); at != std::string::npos; at = script.find("blob(\"", at + 1)) {
    const size_t start = at + 6, end = script.find('"', start);
    if (end == std::string::npos) break;
    const std::string name = script.substr(start, end - start);
    if (!seen.insert(name).second) continue;
    const std::filesystem::path beside = script_path.parent_path() / name;
    std::string bytes;
    if (!read_file(std::filesystem::is_regular_file(beside) ? beside : std::filesystem::path(name), bytes)) {
      error = "cannot read blob file " + name + " (beside the script or in the working directory)";
      return false;
    }
    total += bytes.size();
    if (total > kMaxBlobBytes) {
      error = "the dump's blob files hold more than " + std::to_string(kMaxBlobBytes >> 20) + " MiB, more than a page can carry";
      return false;
    }
    if (seen.size() > 1) out += ',';
    out += "\"" + json_text(name) + "\":\"" + base64(bytes) + "\"";
  }
  out += "}";
  return true;
}

}  // namespace

int run_webgl(const std::vector<std::string_view>& args) {
  using cli::usage_error;
  std::string script_path, out_dir, module, mode = "per-vertex";
  int width = 256, height = 256;
  long max_vertices = 1'000'000, frame = -1;
  bool uber = false, viewer = false, sweep = false;
  auto number = [](std::string_view text, long lo, long hi, long& v) {
    char* end = nullptr;
    const std::string s(text);
    v = std::strtol(s.c_str(), &end, 10);
    return !s.empty() && *end == '\0' && v >= lo && v <= hi;
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    auto value = [&]() -> std::optional<std::string_view> {
      if (i + 1 >= args.size()) return std::nullopt;
      return args[++i];
    };
    if (a == "--out" || a == "--width" || a == "--height" || a == "--mode" || a == "--module" || a == "--max-vertices" ||
        a == "--frame") {
      const auto v = value();
      if (!v) return usage_error(std::string(a) + " needs a value");
      long n = 0;
      if (a == "--out") out_dir = *v;
      else if (a == "--module") module = *v;
      else if (a == "--mode") {
        if (*v != "per-vertex" && *v != "per-fragment") return usage_error("--mode takes per-vertex or per-fragment");
        mode = *v;
      } else if (a == "--frame") {
        if (!number(*v, 0, 1'000'000'000, frame)) return usage_error("--frame takes one frame number N (0 is the first)");
      } else if (a == "--max-vertices") {
        if (!number(*v, 1, 100'000'000, n)) return usage_error("--max-vertices takes a count in [1, 100000000]");
        max_vertices = n;
      } else {
        if (!number(*v, 1, 4096, n)) return usage_error(std::string(a) + " takes pixels in [1, 4096]");
        (a == "--width" ? width : height) = static_cast<int>(n);
      }
    } else if (a == "--uber") {
      uber = true;
    } else if (a == "--viewer") {
      viewer = true;
    } else if (a == "--sweep") {
      sweep = true;
    } else if (a.starts_with("-")) {
      return usage_error("unknown option " + std::string(a));
    } else if (script_path.empty()) {
      script_path = a;
    } else {
      return usage_error("webgl takes one SCRIPT");
    }
  }
  if (script_path.empty()) return usage_error("webgl needs a SCRIPT");
  if (out_dir.empty()) return usage_error("webgl needs --out DIR");
  // Parsed here too, so that a script with a syntax error is refused with its location.
  if (!cli::load_or_report(script_path)) return cli::kExitUsage;
  std::string script, module_js;
  if (!read_file(script_path, script)) {
    std::cerr << "ffl: cannot read " << script_path << "\n";
    return cli::kExitUsage;
  }
  const std::filesystem::path module_path = find_module(module);
  if (!read_file(module_path, module_js)) {
    std::cerr << "ffl: webgl needs ffl's WebAssembly module, and " << module_path.string()
              << " cannot be read: build it with ./run web, or name it with --module FILE\n";
    return cli::kExitUsage;
  }
  std::string blobs, blob_error;
  if (!blobs_json(script, script_path, blobs, blob_error)) {
    std::cerr << "ffl: " << blob_error << "\n";
    return cli::kExitUsage;
  }
  if (module_js.find("</script") != std::string::npos) {
    std::cerr << "ffl: " << module_path.string() << " holds \"</script\", which cannot be inlined in a page\n";
    return cli::kExitUsage;
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "ffl: cannot create " << out_dir << ": " << ec.message() << "\n";
    return cli::kExitUsage;
  }
  const std::string name = std::filesystem::path(script_path).filename().string();
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ffl</title>\n"
       << "<style>body{font:14px sans-serif;margin:1em} canvas,img{border:1px solid #ccc;margin-right:1em;"
          "image-rendering:pixelated} #ffl-message{color:#b00;font-weight:bold} pre{color:#555}"
          " #ffl-controls label{display:inline-block;margin:0.2em 1em 0.2em 0}</style></head>\n"
       << "<body><h1>ffl: " << html_text(name) << " (" << mode << (uber ? ", uber" : "") << ")</h1>\n"
       << "<p id=\"ffl-message\"></p>\n<canvas id=\"ffl-canvas\"></canvas><img id=\"ffl-frame\" alt=\"\">\n"
       << (viewer ? "<p>Drag on the left image to turn the light.</p><div id=\"ffl-controls\"></div>\n"
                    "<p id=\"ffl-difference\"></p><h2>Key</h2><pre id=\"ffl-key\"></pre>\n"
                    "<h2>Vertex shader</h2><pre id=\"ffl-vertex-shader\"></pre><h2>Fragment shader</h2>"
                    "<pre id=\"ffl-fragment-shader\"></pre>\n"
                  : "")
       << "<pre id=\"ffl-renderer\"></pre><pre id=\"ffl-notes\"></pre><pre id=\"ffl-vertices\" hidden></pre><pre id=\"ffl-sweep\"></pre>\n"
       << "<script type=\"application/json\" id=\"ffl-options\">{\"width\":" << width << ",\"height\":" << height
       << ",\"file\":\"" << json_text(name) << "\",\"mode\":\"" << mode << "\",\"uber\":" << (uber ? "true" : "false") << ",\"viewer\":" << (viewer ? "true" : "false") << ",\"sweep\":" << (sweep ? "true" : "false") << ",\"frame\":" << frame << ",\"max_vertices\":" << max_vertices
       << "}</script>\n<script type=\"text/plain\" id=\"ffl-script\">" << base64(script) << "</script>\n"
       << "<script type=\"application/json\" id=\"ffl-blobs\">" << blobs << "</script>\n"
       << "<script>\n" << module_js << "\n</script>\n<script>\n" << kWebPageJs << "\n</script>\n</body></html>\n";
  const std::filesystem::path page = std::filesystem::path(out_dir) / "index.html";
  {
    std::ofstream out(page.string() + ".tmp", std::ios::binary);
    out << html.str();
    if (!out) {
      std::cerr << "ffl: cannot write " << page.string() << "\n";
      return cli::kExitUsage;
    }
  }
  std::filesystem::rename(page.string() + ".tmp", page, ec);
  if (ec) {
    std::cerr << "ffl: cannot write " << page.string() << ": " << ec.message() << "\n";
    return cli::kExitUsage;
  }
  std::cout << "wrote " << page.string() << " (" << width << "x" << height << ", " << mode << (uber ? ", uber" : "")
            << "; open it in a browser with WebGL2)\n";
  return cli::kExitOk;
}

}  // namespace ffl
