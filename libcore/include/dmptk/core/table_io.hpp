// Reading and writing tables and streams of tables in text (CSV) and binary form.
// The formats are specified in man/man5/dmptk-table.5.
#pragma once

#include "dmptk/core/io.hpp"
#include "dmptk/core/table.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace dmptk {

enum class TableFormat { text, binary };

// The 8 bytes every binary table starts with.
inline constexpr char binary_magic[8] = {'\x89', 'D', 'M', 'P', 'T', 'K', '\r', '\n'};
inline constexpr std::uint32_t binary_version = 1;

// Next table of a stream, text or binary (told apart by its first byte);
// nullopt at end of input. Throws Error with "file:line" on malformed input.
std::optional<Table> read_table(Input& in);
// Every table of the input; throws if there is none.
std::vector<Table> read_tables(Input& in);
// Exactly one table; throws if there is none or more than one.
Table read_one_table(Input& in);

// A text table ends with a blank line, so tables can follow one another.
void write_table(Output& out, const Table& table, TableFormat format = TableFormat::text);

// Incremental text table for streaming rows (an environment's outcome rows).
class RowWriter {
 public:
  RowWriter(Output& out, std::vector<std::pair<std::string, std::string>> metadata,
            std::vector<std::string> columns);
  // Writes the header before the first row.
  void write_row(std::span<const double> values);
  // Ends the table with its blank line (after the last row), so that streams
  // of outcome tables concatenate; a later row starts a new table.
  void finish();
  std::size_t columns() const { return columns_.size(); }

 private:
  Output* out_;
  std::vector<std::pair<std::string, std::string>> metadata_;
  std::vector<std::string> columns_;
  bool header_written_ = false;
};

}  // namespace dmptk
