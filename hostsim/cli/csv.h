#pragma once
// CSV in and out for the `stiffis` subcommands (host tool: iostreams, exceptions).
//
// Reading: RFC 4180 as spreadsheets write it: comma separator, fields optionally in double
// quotes ("" is a quote inside), quoted fields may hold commas and newlines, LF or CRLF line
// ends, blank lines skipped. The first record is the header; every later record must have as
// many fields. Header names are matched ignoring ASCII case, by every subcommand alike (`Q1`
// is `q1`, as rule-file names are), so two names differing only in case are duplicates. Every
// error names the source, the 1-based line (of the file, header = line 1) and,
// for a field, the 1-based column number and its header name:
//   stdin:3: column 2 'q2': not a number: 'abc'
//
//   CsvReader in(std::cin, "stdin");
//   const std::size_t q2 = in.require_column("q2");
//   CsvRow row;
//   while (in.next(row)) { double v = in.number(row, q2); ... }
//
// Writing: fields quoted only when they need it; numbers as %.17g (round-trips a double).

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stiffis::cli {

/// Malformed CSV or a bad field; what() is the full "source:line: ..." message.
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bytes one record may hold. Rows are streamed, so a CSV may be of any length, but a record
/// is kept whole: without a bound, input without line ends (/dev/zero) would grow until
/// std::bad_alloc. A row of the widest accepted input is well under 10 kB.
inline constexpr std::size_t kMaxCsvRecordBytes = std::size_t{1} << 20;

/// One data record.
struct CsvRow {
  std::vector<std::string> fields;  ///< as read, quotes removed, not trimmed
  std::size_t line = 0;             ///< 1-based line where the record starts
};

/// Streaming reader; reads the header in the constructor.
class CsvReader {
 public:
  /// Reads the header from `in`; `source` names the stream in messages ("stdin", a path).
  /// Throws CsvError if the input is empty or the header has an empty or duplicate name
  /// (ignoring case).
  CsvReader(std::istream& in, std::string source);

  /// Header names (blanks around each trimmed), in file order.
  [[nodiscard]] const std::vector<std::string>& header() const { return header_; }
  /// 0-based index of the column named `name` (ASCII case-insensitive), or nullopt.
  [[nodiscard]] std::optional<std::size_t> find_column(std::string_view name) const;
  /// find_column() or CsvError "source:1: no column 'name' in the header (columns: a, b, c)".
  [[nodiscard]] std::size_t require_column(std::string_view name) const;

  /// Read the next record into `row`; false at end of input. Throws CsvError on an unterminated
  /// quote, a field-count mismatch ("source:4: 2 fields, the header has 3"), a record longer
  /// than kMaxCsvRecordBytes or a failed read of the stream.
  bool next(CsvRow& row);

  /// The field `column` of `row` as a finite double (blanks allowed around it), else CsvError
  /// "source:line: column N 'name': not a number: 'text'" (or "empty field").
  [[nodiscard]] double number(const CsvRow& row, std::size_t column) const;
  /// "source:line: column N 'name'" for messages of the caller's own.
  [[nodiscard]] std::string where(const CsvRow& row, std::size_t column) const;
  /// The source name given to the constructor.
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  bool read_record(std::vector<std::string>& fields, std::size_t& start_line);

  std::istream& in_;
  std::string source_;
  std::vector<std::string> header_;
  std::size_t line_ = 0;  // lines consumed so far
};

/// A double as %.17g (shortest form that round-trips is not guaranteed, exactness is).
[[nodiscard]] std::string format_double(double value);

/// Row-at-a-time writer. Rows are written whole; flush() or the destructor pushes them out.
/// A flush that fails (disk full, closed stdout) throws std::runtime_error "stdout: <errno
/// text>" (for std::cout; "output: write failed" for other streams), so a run stops at the
/// first lost row instead of computing the rest for nobody.
class CsvWriter {
 public:
  /// Writes to `out`; with `flush_each_row` every end_row() flushes (for pipes that must not lose
  /// rows already computed when a later row fails).
  explicit CsvWriter(std::ostream& out, bool flush_each_row = false);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter();

  /// Append a text field (quoted if it contains a comma, quote, CR or LF, or leading/trailing
  /// blanks).
  CsvWriter& field(std::string_view text);
  /// Append a number as %.17g.
  CsvWriter& field(double value);
  /// Terminate the current row with '\n'.
  void end_row();
  /// A whole row of text fields.
  void row(const std::vector<std::string>& fields);
  /// Flush the underlying stream.
  void flush();

 private:
  std::ostream& out_;
  bool flush_each_row_;
  bool row_started_ = false;
};

}  // namespace stiffis::cli
