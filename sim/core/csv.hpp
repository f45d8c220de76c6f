// The one CSV module of the project: tables written in SI units (never a non-finite number) and
// tables read back by column name, with errors that name the file, the line and the column.
// Run outputs, reduced-model tables, shift-experiment cases and influence tables all go through it.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace pushbelt {

using CsvCell = std::variant<double, std::string>;

// A table built row by row and written as text: numbers with 10 significant digits.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  // Throws std::runtime_error for a non-finite number: a model bug, never written as NaN.
  void add(const std::vector<CsvCell>& row);
  std::string text() const;
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<CsvCell>> rows_;
};

// How a reader treats a row with a different number of cells than the header.
enum class CsvShortRow {
  ends_table,  // a file still being written (or cut by a kill): the table ends there
  is_error,    // a file that must be whole: InputError naming the line
};

// Largest text file the project reads (scenarios, tables, run outputs): larger is an error, so a
// device or a wrong file cannot make a reader grow without bound.
inline constexpr std::size_t max_input_file_bytes = std::size_t(256) << 20;

// The whole text of a regular file of at most `limit` bytes. Throws InputError naming `path` (and
// `key` when the file was named by a scenario key) for a missing file, a directory, a device, a
// FIFO or a file that is too large.
std::string read_text_file(const std::string& path, std::size_t limit = max_input_file_bytes, const std::string& key = {});

// A CSV file with a header row: every column by name, numeric where it parses. Lines starting with
// '#' and empty lines are skipped; cells are trimmed of blanks and a CR line ending.
class CsvColumns {
 public:
  // Throws InputError naming the file when it cannot be read or has no header.
  static CsvColumns read(const std::string& path, CsvShortRow short_row = CsvShortRow::ends_table);
  static CsvColumns parse(const std::string& text, const std::string& what, CsvShortRow short_row = CsvShortRow::ends_table);

  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& header() const { return header_; }
  bool has(const std::string& column) const { return text_.count(column) > 0; }
  // Throws InputError (naming the file and the column) for a missing column or, for numbers, a
  // cell that is not a number (naming its line too); finite_numbers refuses inf and nan as well.
  const std::vector<std::string>& text(const std::string& column) const;
  std::vector<double> numbers(const std::string& column) const;
  std::vector<double> finite_numbers(const std::string& column) const;
  // The file line of data row `row` (for messages).
  int line_of(std::size_t row) const { return row < lines_.size() ? lines_[row] : 0; }
  const std::string& what() const { return what_; }

 private:
  std::string what_;
  std::size_t rows_ = 0;
  std::vector<std::string> header_;
  std::vector<int> lines_;
  std::map<std::string, std::vector<std::string>> text_;
};

// The cells of one CSV line (no quoting: the project writes none), each trimmed.
std::vector<std::string> split_csv_line(const std::string& line);
// A number of a CSV cell (strtod's syntax, the whole cell), or false; with require_finite, inf and
// nan are refused too.
bool parse_csv_number(const std::string& cell, double& out, bool require_finite = false);

}  // namespace pushbelt
