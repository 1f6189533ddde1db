// Errors that tools report as `tool: where: message` (DESIGN §8).
#pragma once

#include <stdexcept>
#include <string>

namespace dmptk {

// Exit status a tool gives for an error of this kind.
enum class ErrorKind { data = 1, usage = 2 };

class Error : public std::runtime_error {
 public:
  // `where` is "file:line", "file: byte N" or empty; `message` says what is wrong.
  Error(std::string where, std::string message, ErrorKind kind = ErrorKind::data);

  const std::string& where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }
  ErrorKind kind() const noexcept { return kind_; }

 private:
  std::string where_;
  std::string message_;
  ErrorKind kind_;
};

// A bad option or argument: the tool exits 2 and points at --help.
[[noreturn]] void throw_usage(std::string message);
// Bad data without a more precise location than `where`.
[[noreturn]] void throw_data(std::string where, std::string message);

}  // namespace dmptk
