#include "dmptk/core/error.hpp"

namespace dmptk {

namespace {
// A parameter is "\x1e" key "\x1f" meaning "\x1e" inside a message: bytes that
// no message of the library's own holds, and that shown data never carries
// unescaped.
constexpr char mark = '\x1e', split = '\x1f';

std::string by_meaning(std::string_view, std::string_view meaning) { return std::string(meaning); }
}  // namespace

std::string parameter(std::string_view key, std::string_view meaning) {
  std::string text(1, mark);
  text.append(key).append(1, split).append(meaning).append(1, mark);
  return text;
}

std::string render(std::string_view message, const ShowParameter& show) {
  std::string out;
  out.reserve(message.size());
  for (std::size_t at = 0; at < message.size();) {
    const std::size_t open = message.find(mark, at);
    const std::size_t middle =
        open == std::string_view::npos ? open : message.find(split, open + 1);
    const std::size_t close =
        middle == std::string_view::npos ? middle : message.find(mark, middle + 1);
    if (close == std::string_view::npos) {
      out.append(message.substr(at));
      break;
    }
    out.append(message.substr(at, open - at));
    out.append(show(message.substr(open + 1, middle - open - 1),
                    message.substr(middle + 1, close - middle - 1)));
    at = close + 1;
  }
  return out;
}

std::string compose(const std::string& where, const std::string& message) {
  return where.empty() ? message : where + ": " + message;
}

Error::Error(std::string where, std::string message, ErrorKind kind)
    : std::runtime_error(compose(where, render(message, by_meaning))),
      where_(std::move(where)),
      message_(std::move(message)),
      kind_(kind) {}

void throw_usage(std::string message) { throw Error("", std::move(message), ErrorKind::usage); }

void throw_data(std::string where, std::string message) {
  throw Error(std::move(where), std::move(message), ErrorKind::data);
}

}  // namespace dmptk
