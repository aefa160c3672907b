// `hump view RESULT.json -o DIR [--serve PORT]`: a static page that plays a plan in the browser
// (docs/viewer.md). Writes the page files of report/viewer_page.hpp into DIR: the viewer bundle
// built from viewer/ (scripts/setup) and the result beside it as a script (`result-data.js`), so
// the page opens from file:// with no fetch. `--serve` then serves DIR on 127.0.0.1 until
// interrupted.
// Exit 0 ok, 2 the result is not a readable result document, 1 no bundle or any other failure.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hump/io/atomic_file.hpp"
#include "hump/io/input_error.hpp"
#include "hump/io/result_json.hpp"
#include "hump/report/viewer_page.hpp"

namespace hump::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ViewArgs {
  std::string result;
  std::string output;
  int port = -1;  ///< < 0: do not serve
};

// 1-based line and column of byte `offset` of `text`.
std::pair<int, int> line_column(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// Where a top-level key is written: its first `"key":` in the text (the writer puts the
// top-level keys first in their own lines); {0, 0} when absent.
std::pair<int, int> locate_key(const std::string& text, const std::string& key) {
  const std::string quoted = "\"" + key + "\"";
  for (std::size_t at = text.find(quoted); at != std::string::npos;
       at = text.find(quoted, at + 1)) {
    std::size_t k = at + quoted.size();
    while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    if (k < text.size() && text[k] == ':') return line_column(text, at);
  }
  return {0, 0};
}

// "an object", "an array", "a string", …: a JSON value's kind for messages.
std::string kind_of(const json& v) {
  const std::string name = v.type_name();
  if (v.is_null()) return "null";
  return (name[0] == 'a' || name[0] == 'o' ? "an " : "a ") + name;
}

// The result document, parsed and checked for what the page cannot do without; the page
// checks the rest itself and shows its own errors.
json read_result(const std::string& path, const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const auto [line, column] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    if (const std::size_t colon = what.find(": "); colon != std::string::npos)
      what = what.substr(colon + 2);  // drop nlohmann's "[json.exception.parse_error.101] "
    throw InputError(path, line, column, "result",
                     "found invalid JSON (" + what + "), expected a result document of hump plan");
  }
  if (!doc.is_object())
    throw InputError(
        path, 1, 1, "result",
        "found " + kind_of(doc) + ", expected a result document (an object) of hump plan");
  const auto [sl, sc] = locate_key(text, "schema");
  if (!doc.contains("schema") || !doc["schema"].is_string() || doc["schema"] != kResultSchema)
    throw InputError(path, sl, sc, "schema",
                     "found " + (doc.contains("schema") ? doc["schema"].dump() : "no schema key") +
                         ", expected \"" + kResultSchema + "\"");
  struct Needed {
    const char* key;
    json::value_t type;
    const char* hint;
  };
  for (const Needed& n :
       {Needed{"movements", json::value_t::array, "an array"},
        Needed{"model", json::value_t::object,
               "an object (results written before the viewer lack it: "
               "run hump plan again)"},
        Needed{"scene", json::value_t::object, "an object (run hump plan again)"}}) {
    const auto [line, column] = locate_key(text, n.key);
    if (!doc.contains(n.key))
      throw InputError(path, 0, 0, n.key, std::string("found no such key, expected ") + n.hint);
    if (doc[n.key].type() != n.type)
      throw InputError(path, line, column, n.key,
                       "found " + kind_of(doc[n.key]) + ", expected " + n.hint);
  }
  return doc;
}

// --- A minimal static HTTP server on loopback (GET and HEAD, one request per connection) ---

const char* content_type(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

void send_all(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;  // the client went away
    sent += static_cast<std::size_t>(n);
  }
}

void respond(int fd, int status, const char* reason, const char* type, const std::string& body,
             bool head) {
  std::string out = "HTTP/1.0 " + std::to_string(status) + " " + reason + "\r\n";
  out += std::string("Content-Type: ") + type + "\r\n";
  out += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  out += "Cache-Control: no-store\r\nConnection: close\r\n\r\n";
  if (!head) out += body;
  send_all(fd, out);
}

// The file a request path names inside `root`, or empty when it names none (or escapes).
fs::path resolve(const fs::path& root, std::string target) {
  if (const std::size_t q = target.find_first_of("?#"); q != std::string::npos) target.resize(q);
  std::string path;
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i] == '%' && i + 2 < target.size() &&
        std::isxdigit(static_cast<unsigned char>(target[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(target[i + 2]))) {
      path += static_cast<char>(std::stoi(target.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += target[i];
    }
  }
  if (path.empty() || path[0] != '/' || path.find('\0') != std::string::npos) return {};
  if (path.back() == '/') path += "index.html";
  const fs::path file = fs::weakly_canonical(root / path.substr(1));
  const std::string r = root.string() + "/";
  if (file.string().compare(0, r.size(), r) != 0) return {};
  return fs::is_regular_file(file) ? file : fs::path{};
}

void handle(int fd, const fs::path& root) {
  std::string request;
  char buffer[2048];
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < 16384) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    request.append(buffer, static_cast<std::size_t>(n));
  }
  std::istringstream line(request.substr(0, request.find("\r\n")));
  std::string method, target;
  line >> method >> target;
  const bool head = method == "HEAD";
  if (method != "GET" && !head) {
    respond(fd, 405, "Method Not Allowed", "text/plain", "only GET and HEAD\n", false);
    return;
  }
  const fs::path file = resolve(root, target);
  if (file.empty()) {
    respond(fd, 404, "Not Found", "text/plain", "not found\n", head);
    return;
  }
  respond(fd, 200, "OK", content_type(file), read_file_bytes(file.string()), head);
}

[[noreturn]] void serve(const fs::path& dir, int port) {
  const fs::path root = fs::canonical(dir);
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listener < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only: never reachable from outside
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(listener, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listener, 16) != 0)
    throw std::runtime_error("cannot serve on 127.0.0.1:" + std::to_string(port) + ": " +
                             std::strerror(errno));
  socklen_t len = sizeof addr;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&addr), &len);
  std::cout << "serving " << dir.string() << " at http://127.0.0.1:" << ntohs(addr.sin_port)
            << "/ (Ctrl-C to stop)" << std::endl;
  for (;;) {
    const int fd = ::accept(listener, nullptr, nullptr);
    if (fd < 0) continue;
    // A client that sends nothing must not hold the (single-threaded) server.
    timeval timeout{5, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    try {
      handle(fd, root);
    } catch (const std::exception& e) {
      std::cerr << "serve: " << e.what() << "\n";
    }
    ::close(fd);
  }
}

int run_view(const ViewArgs& args) {
  if (!fs::is_regular_file(args.result))
    throw InputError(args.result, 0, 0, "", "found no such file, expected a result document");
  const std::string text = read_file_bytes(args.result);
  read_result(args.result, text);
  const fs::path out = args.output;
  for (const auto& [name, content] :
       viewer_page_files(text, fs::path(args.result).filename().string()))
    write_file_atomically((out / name).string(), content);
  std::cout << "wrote " << (out / "index.html").string() << " (open file://"
            << fs::absolute(out / "index.html").lexically_normal().string()
            << "; #movement=N opens movement N, from 0)\n";
  if (args.port >= 0) serve(out, args.port);
  return kExitOk;
}

}  // namespace

Command add_view_command(CLI::App& root) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* sub = root.add_subcommand("view", "Write a page that plays a result in the browser");
  sub->footer(
      "DIR receives the viewer (viewer/dist of hump's data folder, built by scripts/setup; "
      "HUMP_DATA_DIR names the data folder, HUMP_VIEWER_DIST another bundle) and the result; "
      "open DIR/index.html. See docs/viewer.md.");
  sub->add_option("result", args->result, "Result file of hump plan (JSON)")->required();
  sub->add_option("-o,--output", args->output, "Folder to write the page into")->required();
  sub->add_option("--serve", args->port,
                  "Then serve the folder on http://127.0.0.1:PORT/ until interrupted (0: any "
                  "free port)")
      ->check(CLI::Range(0, 65535));
  return {sub, [args] { return run_view(*args); }};
}

}  // namespace hump::cli
