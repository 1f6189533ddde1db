// Helpers shared by the unit tests that read tables from strings.
#pragma once

#include "dmptk/core/error.hpp"
#include "dmptk/core/table_io.hpp"

#include <functional>
#include <string>

namespace dmptk::test_support {

// The one table of `text`, read as from a file named "in".
inline Table parse_table(const std::string& text) {
  Input in = Input::from_string(text, "in");
  return read_one_table(in);
}

// The message of the Error that `body` throws on the table of `text`, or "" if none.
inline std::string error_of(const std::string& text,
                            const std::function<void(const Table&)>& body) {
  try {
    body(parse_table(text));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace dmptk::test_support
