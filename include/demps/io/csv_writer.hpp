#pragma once
// CSV output for profiles and time series: a header row, then rows of numbers written with fmt's "{}",
// the shortest text that reads back to the same double (full round-trip precision, no fixed digits).
// Non-finite values are written as nan, inf, -inf (Python's float() and numpy read them).
//
// Two writers with two guarantees:
//  - CsvTable::write  : the whole file is replaced atomically (temporary + rename); never partial.
//  - CsvAppender      : append-only, line-complete. Each row is handed to the kernel in one write and
//                       flushed, so a killed run loses at most the row being written; reopening in
//                       append mode first cuts off a trailing partial line, if any.
#include "demps/core/errors.hpp"
#include "demps/io/atomic_file.hpp"
#include "demps/io/io_error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <ranges>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

namespace demps::io {

/// One header cell, quoted as RFC 4180 says when it holds a comma, quote or line break.
inline std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

namespace detail {
inline std::string csv_header_line(const std::vector<std::string>& header) {
  std::string line;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) line += ',';
    line += csv_field(header[i]);
  }
  line += '\n';
  return line;
}
inline void csv_append_row(std::string& out, std::span<const double> row) {
  auto it = std::back_inserter(out);
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i) out += ',';
    fmt::format_to(it, "{}", row[i]);
  }
  out += '\n';
}
inline void check_header(const std::vector<std::string>& header) {
  if (header.empty()) throw InvalidParameter("csv header", "(empty)", "at least one column name");
}
inline void check_row(std::size_t got, std::size_t want) {
  if (got != want)
    throw InvalidParameter("csv row length", fmt::format("{}", got), fmt::format("exactly {} (the header)", want));
}
}  // namespace detail

/// A table held in memory and written at once. Integers are exact up to 2^53 (values are doubles).
class CsvTable {
public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) { detail::check_header(header_); }

  /// A table from equally long columns (any contiguous ranges of arithmetic values), one per header name.
  template <std::ranges::contiguous_range... Columns>
  static CsvTable from_columns(std::vector<std::string> header, const Columns&... columns) {
    static_assert(sizeof...(Columns) > 0, "a table needs at least one column");
    CsvTable t(std::move(header));
    detail::check_row(sizeof...(Columns), t.header_.size());
    const std::size_t sizes[] = {static_cast<std::size_t>(std::ranges::size(columns))...};
    const std::size_t n = sizes[0];
    bool same = true;
    for (std::size_t s : sizes) same = same && s == n;
    if (!same) throw InvalidParameter("csv column length", "unequal", fmt::format("all columns of length {}", n));
    t.rows_.reserve(n * t.header_.size());
    for (std::size_t i = 0; i < n; ++i) (t.rows_.push_back(static_cast<double>(std::ranges::data(columns)[i])), ...);
    return t;
  }

  void add_row(std::span<const double> row) {
    detail::check_row(row.size(), header_.size());
    rows_.insert(rows_.end(), row.begin(), row.end());
  }
  void add_row(std::initializer_list<double> row) { add_row(std::span<const double>(row.begin(), row.size())); }

  const std::vector<std::string>& header() const noexcept { return header_; }
  std::size_t rows() const noexcept { return rows_.size() / header_.size(); }
  double at(std::size_t row, std::size_t col) const { return rows_.at(row * header_.size() + col); }

  std::string to_string() const {
    std::string out = detail::csv_header_line(header_);
    const std::size_t k = header_.size();
    for (std::size_t r = 0; r < rows(); ++r) detail::csv_append_row(out, std::span<const double>(rows_).subspan(r * k, k));
    return out;
  }

  /// Replace path atomically with this table.
  void write(const std::filesystem::path& path, Durability durability = Durability::process_crash) const {
    write_file_atomically(path, to_string(), durability);
  }

private:
  std::vector<std::string> header_;
  std::vector<double> rows_;  // row-major
};

/// A time series written one row at a time during a long run (append-only, line-complete).
class CsvAppender {
public:
  enum class Mode {
    truncate,  ///< start a new file (header first)
    append     ///< continue an existing file with the same header (e.g. after a restart); create if absent
  };

  /// In append mode, rows whose first column is greater than keep_up_to are cut first: a run restarted
  /// from a checkpoint at time t passes t, so the rows the stopped run wrote after its checkpoint go.
  CsvAppender(std::filesystem::path path, const std::vector<std::string>& header, Mode mode = Mode::truncate,
              double keep_up_to = std::numeric_limits<double>::infinity())
      : path_(std::move(path)), columns_(header.size()) {
    detail::check_header(header);
    const std::string header_line = detail::csv_header_line(header);
    bool need_header = true;
    if (mode == Mode::append) need_header = !prepare_append(header_line, keep_up_to);
    errno = 0;
    file_ = std::fopen(path_.c_str(), mode == Mode::append ? "ab" : "wb");
    if (!file_) throw IoError(path_, fmt::format("cannot open: {}", detail::errno_text(errno)));
    std::setvbuf(file_, nullptr, _IOFBF, std::size_t(1) << 16);
    if (need_header) emit(header_line);
  }
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;
  ~CsvAppender() {
    if (file_) std::fclose(file_);
  }

  void row(std::span<const double> values) {
    detail::check_row(values.size(), columns_);
    line_.clear();
    detail::csv_append_row(line_, values);
    emit(line_);
  }
  void row(std::initializer_list<double> values) { row(std::span<const double>(values.begin(), values.size())); }

  const std::filesystem::path& path() const noexcept { return path_; }

private:
  /// True when the file exists with this header (then no header is written). Cuts a partial last line.
  bool prepare_append(const std::string& header_line, double keep_up_to) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path_, ec) || fs::file_size(path_, ec) == 0) return false;
    std::ifstream in(path_, std::ios::binary);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    if (content.find('\n') == std::string::npos && header_line.compare(0, content.size(), content) == 0) {
      // Killed while writing the header itself: nothing complete to keep; start the file again.
      fs::resize_file(path_, 0, ec);
      if (ec) throw IoError(path_, fmt::format("cannot cut the partial header: {}", ec.message()));
      return false;
    }
    if (content.compare(0, header_line.size(), header_line) != 0)
      throw IoError(path_, fmt::format("cannot append: the existing header differs from '{}'",
                                       header_line.substr(0, header_line.size() - 1)));
    std::size_t complete = content.rfind('\n') + 1;  // the header ends with '\n', so found
    for (std::size_t at = header_line.size(); at < complete; at = content.find('\n', at) + 1)
      if (std::strtod(content.c_str() + at, nullptr) > keep_up_to) {
        complete = at;
        break;
      }
    if (complete != content.size()) {
      fs::resize_file(path_, complete, ec);
      if (ec) throw IoError(path_, fmt::format("cannot cut the partial last line: {}", ec.message()));
    }
    return true;
  }
  void emit(const std::string& line) {
    errno = 0;
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
      throw IoError(path_, fmt::format("write failed: {}", detail::errno_text(errno)));
  }

  std::filesystem::path path_;
  std::size_t columns_;
  std::FILE* file_ = nullptr;
  std::string line_;
};

}  // namespace demps::io
