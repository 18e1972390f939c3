#pragma once
// The one CSV reader and writer of every file forage writes and reads back (trajectory.csv,
// runs.csv), RFC 4180: fields separated by ',', records ended by '\n' (a "\r\n" is read too),
// a field quoted with '"' when it holds a comma, a quote, a CR or a LF, a quote inside doubled.
// Python's csv module reads what append_field writes and writes what CsvReader reads
// (tests/io/csv_test.cpp checks both ways on random strings).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace forage::io {

/// Appends field to out, quoted only when it must be.
void append_csv_field(std::string& out, std::string_view field);

/// field as append_csv_field writes it.
std::string csv_field(std::string_view field);

/// Appends a record: the fields joined by ',', then '\n'. A record of one empty field is
/// written `""`, so that it is not read back as an empty line.
void append_csv_record(std::string& out, const std::vector<std::string>& fields);

/// Reads the records of a text one by one, without copying the text.
class CsvReader {
 public:
  explicit CsvReader(std::string_view text, std::size_t pos = 0) : text_(text), pos_(pos) {}

  /// Reads the next record into fields, reusing their storage. False when the text is
  /// exhausted. A quote that opens a field runs to the closing quote, across line breaks; a
  /// quote elsewhere in a field is taken as it is (as Python's csv does).
  bool next(std::vector<std::string>& fields);

  /// The 1-based line on which the last record began.
  std::size_t line() const { return line_; }
  /// The offset just past the last record (past its line break).
  std::size_t end() const { return pos_; }
  /// False when the last record ended with the text, not a line break: a torn last line, or a
  /// quoted field never closed.
  bool complete() const { return complete_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t next_line_ = 1;
  std::size_t line_ = 0;
  bool complete_ = true;
};

}  // namespace forage::io
