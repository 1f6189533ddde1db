// Errors that tools report as `tool: where: message` (doc/design.md §8).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dmptk {

// Exit status a tool gives for an error of this kind.
enum class ErrorKind { data = 1, usage = 2 };

// A parameter of the caller, named inside a message: a library user reads
// `meaning` ("the bandwidth"); a tool shows its option for `key` instead
// (cli::run shows "--bandwidth"). Keys are the tools' long option names.
std::string parameter(std::string_view key, std::string_view meaning);
// `message` with each parameter in it shown as show(key, meaning).
using ShowParameter = std::function<std::string(std::string_view key, std::string_view meaning)>;
std::string render(std::string_view message, const ShowParameter& show);

class Error : public std::runtime_error {
 public:
  // `where` is "file:line", "file: byte N" or empty; `message` says what is
  // wrong, and may name parameters (parameter()).
  Error(std::string where, std::string message, ErrorKind kind = ErrorKind::data);

  const std::string& where() const noexcept { return where_; }
  // As given, parameters unrendered: to embed in another message, or to render().
  const std::string& message() const noexcept { return message_; }
  ErrorKind kind() const noexcept { return kind_; }
  // what() is "where: message" with the parameters named by their concepts.

 private:
  std::string where_;
  std::string message_;
  ErrorKind kind_;
};

// "where: message" (or the message alone when where is empty), unrendered.
std::string compose(const std::string& where, const std::string& message);

// A bad option or argument: the tool exits 2 and points at --help.
[[noreturn]] void throw_usage(std::string message);
// Bad data without a more precise location than `where`.
[[noreturn]] void throw_data(std::string where, std::string message);

}  // namespace dmptk
