#include "csv.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <istream>
#include <ostream>

#include <stiffis/ruleformat/text.h>
#include "args.h"
#include "hostio/standard_output.h"

namespace stiffis::cli {

namespace {

std::string trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return std::string(s);
}

void check_written(std::ostream& out) {
  if (out) return;
  if (&out == &std::cout) {
    throw std::runtime_error("stdout: " +
                             hostio::standard_output_error().value_or("a write failed"));
  }
  throw std::runtime_error("output: write failed");
}

// End of input or a failed read? std::cin reads through stdio and reports a failed read(2)
// as a plain end of file, so its error shows only in ferror(stdin). errno is read(2)'s (EISDIR
// for `< dir`): the streams keep no reason of their own.
void check_read(const std::istream& in, const std::string& source, std::size_t line) {
  if (in.bad() || (&in == &std::cin && std::ferror(stdin) != 0)) {
    throw CsvError(source + ":" + std::to_string(line) + ": read failed: " + std::strerror(errno));
  }
}

}  // namespace

CsvReader::CsvReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  if (!read_record(fields, start)) throw CsvError(source_ + ":1: empty input, expected a header");
  for (std::size_t c = 0; c < fields.size(); ++c) {
    std::string name = trimmed(fields[c]);
    if (c == 0 && name.size() >= 3 && name.compare(0, 3, "\xEF\xBB\xBF") == 0) {
      name.erase(0, 3);  // UTF-8 byte-order mark written by spreadsheet programs
    }
    const std::string where =
        source_ + ":" + std::to_string(start) + ": header column " + std::to_string(c + 1);
    if (name.empty()) throw CsvError(where + ": empty column name");
    for (const auto& h : header_) {
      if (iequals(h, name)) {
        throw CsvError(where + ": duplicate column name '" + name +
                       (h == name ? "'" : "' (as '" + h + "': case is ignored)"));
      }
    }
    header_.push_back(std::move(name));
  }
}

std::optional<std::size_t> CsvReader::find_column(std::string_view name) const {
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (iequals(header_[c], name)) return c;
  }
  return std::nullopt;
}

std::size_t CsvReader::require_column(std::string_view name) const {
  if (auto c = find_column(name)) return *c;
  std::string list;
  for (const auto& h : header_) list += (list.empty() ? "" : ", ") + h;
  throw CsvError(source_ + ":1: no column '" + std::string(name) +
                 "' in the header (columns: " + list + ")");
}

bool CsvReader::read_record(std::vector<std::string>& fields, std::size_t& start_line) {
  fields.clear();
  for (;;) {  // skip blank lines
    const int c = in_.peek();
    if (c == std::char_traits<char>::eof()) {
      check_read(in_, source_, line_ + 1);
      return false;
    }
    if (c == '\n') {
      in_.get();
      ++line_;
      continue;
    }
    if (c == '\r') {
      in_.get();
      continue;
    }
    break;
  }
  start_line = line_ + 1;
  std::size_t record_bytes = 0;
  std::string field;
  bool quoted = false;      // inside a quoted section
  bool was_quoted = false;  // this field had quotes (so "" is an empty field, not missing)
  for (;;) {
    const int c = in_.get();
    if (c == std::char_traits<char>::eof()) {
      check_read(in_, source_, line_ + 1);
      if (quoted) {
        throw CsvError(source_ + ":" + std::to_string(start_line) +
                       ": unterminated quoted field (opened on this line)");
      }
      fields.push_back(std::move(field));
      ++line_;
      return true;
    }
    if (++record_bytes > kMaxCsvRecordBytes) {
      throw CsvError(source_ + ":" + std::to_string(start_line) +
                     ": record longer than 1 MiB (is this a CSV file?)");
    }
    const char ch = static_cast<char>(c);
    if (quoted) {
      if (ch == '"') {
        if (in_.peek() == '"') {
          in_.get();
          field.push_back('"');
        } else {
          quoted = false;
        }
      } else {
        if (ch == '\n') ++line_;
        field.push_back(ch);
      }
      continue;
    }
    if (ch == '"' && (field.empty() || was_quoted)) {
      quoted = true;
      was_quoted = true;
    } else if (ch == ',') {
      fields.push_back(std::move(field));
      field.clear();
      was_quoted = false;
    } else if (ch == '\n') {
      fields.push_back(std::move(field));
      ++line_;
      return true;
    } else if (ch == '\r') {
      if (in_.peek() != '\n') field.push_back(ch);
    } else {
      field.push_back(ch);
    }
  }
}

bool CsvReader::next(CsvRow& row) {
  if (!read_record(row.fields, row.line)) return false;
  if (row.fields.size() != header_.size()) {
    throw CsvError(source_ + ":" + std::to_string(row.line) + ": " +
                   std::to_string(row.fields.size()) + " field" +
                   (row.fields.size() == 1 ? "" : "s") + ", the header has " +
                   std::to_string(header_.size()));
  }
  return true;
}

std::string CsvReader::where(const CsvRow& row, std::size_t column) const {
  return source_ + ":" + std::to_string(row.line) + ": column " + std::to_string(column + 1) +
         " '" + (column < header_.size() ? header_[column] : std::string("?")) + "'";
}

double CsvReader::number(const CsvRow& row, std::size_t column) const {
  if (column >= row.fields.size()) throw CsvError(where(row, column) + ": missing field");
  const std::string& text = row.fields[column];
  if (trimmed(text).empty()) throw CsvError(where(row, column) + ": empty field");
  const auto v = to_finite_double(text);
  if (!v) {
    // A decimal number beyond double's range is out of range, not "not a number".
    fuzzy::Scalar ignored = 0;
    const ruleformat::NumberStatus status = ruleformat::parse_number(trimmed(text), ignored);
    if (status == ruleformat::NumberStatus::kUnderflow) {
      throw CsvError(where(row, column) + ": out of range (underflow: nonzero magnitude below " +
                     "2.2e-308): '" + text + "'");
    }
    if (status == ruleformat::NumberStatus::kOverflow) {
      throw CsvError(where(row, column) + ": out of range (overflow: magnitude above 1.8e308): '" +
                     text + "'");
    }
    throw CsvError(where(row, column) + ": not a number: '" + text + "'");
  }
  return *v;
}

std::string format_double(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

CsvWriter::CsvWriter(std::ostream& out, bool flush_each_row)
    : out_(out), flush_each_row_(flush_each_row) {}

CsvWriter::~CsvWriter() {
  out_.flush();  // errors here are caught by the program's final check of its output
}

CsvWriter& CsvWriter::field(std::string_view text) {
  if (row_started_) out_.put(',');
  row_started_ = true;
  const bool needs_quotes = text.find_first_of(",\"\r\n") != std::string_view::npos ||
                            (!text.empty() && (text.front() == ' ' || text.back() == ' ' ||
                                               text.front() == '\t' || text.back() == '\t'));
  if (!needs_quotes) {
    out_ << text;
    return *this;
  }
  out_.put('"');
  for (char c : text) {
    if (c == '"') out_.put('"');
    out_.put(c);
  }
  out_.put('"');
  return *this;
}

CsvWriter& CsvWriter::field(double value) {
  return field(std::string_view(format_double(value)));
}

void CsvWriter::end_row() {
  out_.put('\n');
  row_started_ = false;
  if (flush_each_row_) flush();
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  for (const auto& f : fields) field(std::string_view(f));
  end_row();
}

void CsvWriter::flush() {
  out_.flush();
  check_written(out_);
}

}  // namespace stiffis::cli
