#include "forage/io/csv.hpp"

namespace forage::io {

void append_csv_field(std::string& out, std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += field;
    return;
  }
  out += '"';
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

std::string csv_field(std::string_view field) {
  std::string out;
  append_csv_field(out, field);
  return out;
}

void append_csv_record(std::string& out, const std::vector<std::string>& fields) {
  if (fields.size() == 1 && fields[0].empty()) {
    out += "\"\"\n";
    return;
  }
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k != 0) out += ',';
    append_csv_field(out, fields[k]);
  }
  out += '\n';
}

bool CsvReader::next(std::vector<std::string>& fields) {
  if (pos_ >= text_.size()) return false;
  line_ = next_line_;
  std::size_t n = 0;
  const auto field = [&]() -> std::string& {
    if (n == fields.size()) fields.emplace_back();
    std::string& f = fields[n++];
    f.clear();
    return f;
  };
  std::string* f = &field();
  bool quoted = false;
  bool was_quoted = false;  // the field opened with a quote: a CR before the line break is its own
  std::size_t i = pos_;
  while (i < text_.size()) {
    const char c = text_[i++];
    if (c == '\n') ++next_line_;
    if (quoted) {
      if (c != '"') {
        *f += c;
      } else if (i < text_.size() && text_[i] == '"') {
        *f += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"' && f->empty() && !was_quoted) {
      quoted = was_quoted = true;
    } else if (c == ',') {
      f = &field();
      was_quoted = false;
    } else if (c == '\n') {
      if (!was_quoted && !f->empty() && f->back() == '\r') f->pop_back();
      fields.resize(n);
      pos_ = i;
      complete_ = true;
      return true;
    } else if (c == '\r' && was_quoted && !quoted && i < text_.size() && text_[i] == '\n') {
      // "\r\n" after a closing quote: the line break, not the field's.
    } else {
      *f += c;
    }
  }
  fields.resize(n);
  pos_ = i;
  complete_ = false;
  return true;
}

}  // namespace forage::io
