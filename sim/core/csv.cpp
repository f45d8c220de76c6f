#include "sim/core/csv.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string join(const std::vector<std::string>& v, char sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : std::string(1, sep)) + s;
  return out;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

void CsvTable::add(const std::vector<CsvCell>& row) {
  if (row.size() != columns_.size()) throw std::logic_error("CSV row of the wrong width");
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (const double* v = std::get_if<double>(&row[i]); v && !std::isfinite(*v)) {
      throw std::runtime_error("non-finite value in column '" + columns_[i] + "' (a model bug; nothing written as NaN)");
    }
  }
  rows_.push_back(row);
}

std::string CsvTable::text() const {
  std::string out = join(columns_, ',') + "\n";
  for (const auto& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      out += std::holds_alternative<double>(row[i]) ? format_number(std::get<double>(row[i])) : std::get<std::string>(row[i]);
    }
    out += '\n';
  }
  return out;
}

std::string read_text_file(const std::string& path, std::size_t limit, const std::string& key) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, 0, key, "missing or not readable", "an existing regular file");
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode) ? "a directory" : S_ISFIFO(st.st_mode) ? "a FIFO" : "a device or special file";
    throw InputError(path, 0, key, std::string("is ") + kind + ", not a regular file", "an existing regular file");
  }
  if (std::size_t(st.st_size) > limit) {
    throw InputError(path, 0, key, "is " + std::to_string(st.st_size) + " bytes, larger than the limit",
                     "a file of at most " + std::to_string(limit) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, key, "missing or not readable", "an existing regular file");
  std::string text(std::size_t(st.st_size), '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(in.gcount()));
  return text;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(trim(cell));
  if (!line.empty() && trim(line).back() == ',') cells.emplace_back();
  return cells;
}

bool parse_csv_number(const std::string& cell, double& out, bool require_finite) {
  if (cell.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(cell.c_str(), &end);
  return errno == 0 && end == cell.c_str() + cell.size() && (!require_finite || std::isfinite(out));
}

CsvColumns CsvColumns::read(const std::string& path, CsvShortRow short_row) {
  return parse(read_text_file(path), path, short_row);
}

CsvColumns CsvColumns::parse(const std::string& text, const std::string& what, CsvShortRow short_row) {
  CsvColumns c;
  c.what_ = what;
  std::stringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!trim(line).empty() && trim(line)[0] != '#') break;
    line.clear();
  }
  if (trim(line).empty()) throw InputError(what, 0, "", "no header row", "a CSV table with a header row");
  c.header_ = split_csv_line(line);
  for (const std::string& h : c.header_) c.text_[h];
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != c.header_.size()) {
      if (short_row == CsvShortRow::ends_table) break;
      throw InputError(what, line_no, "", "has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(c.header_.size()),
                       "one cell per header column");
    }
    for (std::size_t i = 0; i < cells.size(); ++i) c.text_[c.header_[i]].push_back(cells[i]);
    c.lines_.push_back(line_no);
    ++c.rows_;
  }
  return c;
}

const std::vector<std::string>& CsvColumns::text(const std::string& column) const {
  const auto it = text_.find(column);
  if (it == text_.end()) throw InputError(what_, 0, "", "no column '" + column + "'", "a file written by this version of pushbelt");
  return it->second;
}

namespace {

std::vector<double> column_numbers(const CsvColumns& c, const std::string& column, bool require_finite) {
  const std::vector<std::string>& t = c.text(column);
  std::vector<double> out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!parse_csv_number(t[i], out[i], require_finite)) {
      throw InputError(c.what(), c.line_of(i), "", "column '" + column + "' has '" + t[i].substr(0, 40) + "', not a " +
                       (require_finite ? "finite " : "") + "number", require_finite ? "finite numbers" : "numbers");
    }
  }
  return out;
}

}  // namespace

std::vector<double> CsvColumns::numbers(const std::string& column) const { return column_numbers(*this, column, false); }
std::vector<double> CsvColumns::finite_numbers(const std::string& column) const { return column_numbers(*this, column, true); }

}  // namespace pushbelt
