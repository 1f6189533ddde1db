#include "dmptk/error.hpp"

namespace dmptk {

namespace {
std::string compose(const std::string& where, const std::string& message) {
  return where.empty() ? message : where + ": " + message;
}
}  // namespace

Error::Error(std::string where, std::string message, ErrorKind kind)
    : std::runtime_error(compose(where, message)),
      where_(std::move(where)),
      message_(std::move(message)),
      kind_(kind) {}

void throw_usage(std::string message) { throw Error("", std::move(message), ErrorKind::usage); }

void throw_data(std::string where, std::string message) {
  throw Error(std::move(where), std::move(message), ErrorKind::data);
}

}  // namespace dmptk
