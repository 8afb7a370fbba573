#include "inertc/report/json_stream.hpp"

#include <algorithm>
#include <stdexcept>

namespace inertc {

void JsonSink::key(std::string_view key) {
  if (open_.empty() || !open_.back()) throw std::logic_error("JSON: a key outside an object");
  if (has_key_) throw std::logic_error("JSON: two keys without a value");
  key_.assign(key);
  has_key_ = true;
}

const std::string* JsonSink::next_key() {
  if (open_.empty()) {
    if (done_) throw std::logic_error("JSON: a second document");
    done_ = true;
    return nullptr;
  }
  if (open_.back() != has_key_)
    throw std::logic_error(has_key_ ? "JSON: a key in an array" : "JSON: a member without a key");
  if (!has_key_) return nullptr;
  has_key_ = false;
  return &key_;
}

void JsonSink::open(bool object) {
  begin(object, next_key());
  open_.push_back(object);
}

void JsonSink::close() {
  if (open_.empty()) throw std::logic_error("JSON: nothing open to close");
  if (has_key_) throw std::logic_error("JSON: a key without a value");
  open_.pop_back();
  end();
}

namespace {

// nlohmann's pretty printing: each level two columns further in.
constexpr std::size_t kIndent = 2;

// A value with more than this many values in it is written piece by piece: the text of one
// piece stays a few kilobytes however large the value.
constexpr std::size_t kPieceValues = 64;

// Whether `value` holds more than `budget` values, itself included, counting no further.
bool more_values_than(const Json& value, std::size_t& budget) {
  if (budget == 0) return true;
  --budget;
  if (value.is_structured())
    for (const Json& child : value)
      if (more_values_than(child, budget)) return true;
  return false;
}

// Keys that nlohmann writes as they are (no byte it escapes), the common case, need no dump.
bool plain_key(std::string_view key) {
  for (const char c : key) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x80 || c == '"' || c == '\\') return false;
  }
  return true;
}

}  // namespace

void JsonStream::indent(std::size_t columns) {
  static constexpr std::string_view kBlanks = "                                                ";
  while (columns > 0) {
    const std::size_t n = std::min(columns, kBlanks.size());
    out_.write(kBlanks.data(), static_cast<std::streamsize>(n));
    columns -= n;
  }
}

void JsonStream::separate(const std::string* key) {
  if (closing_.empty()) return;  // the document itself
  out_ << (empty_.back() ? "\n" : ",\n");
  empty_.back() = false;
  indent(kIndent * closing_.size());
  if (!key) return;
  if (plain_key(*key))
    out_ << '"' << *key << '"';
  else
    out_ << Json(*key).dump();
  out_ << ": ";
}

void JsonStream::begin(bool object, const std::string* key) {
  separate(key);
  out_ << (object ? '{' : '[');
  closing_.push_back(object ? '}' : ']');
  empty_.push_back(true);
}

void JsonStream::end() {
  const char closing = closing_.back();
  const bool empty = empty_.back();
  closing_.pop_back();
  empty_.pop_back();
  if (!empty) {
    out_ << '\n';
    indent(kIndent * closing_.size());
  }
  out_ << closing;
}

void JsonStream::add(const Json& value, const std::string* key) {
  separate(key);
  write_value(value);
}

void JsonStream::write_value(const Json& value) {
  std::size_t budget = kPieceValues;
  if (!value.is_structured() || !more_values_than(value, budget)) {
    write_indented(value.dump(static_cast<int>(kIndent)));
    return;
  }
  const bool object = value.is_object();
  out_ << (object ? '{' : '[');
  closing_.push_back(object ? '}' : ']');
  empty_.push_back(true);
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (object)
      separate(&it.key());
    else
      separate(nullptr);
    write_value(it.value());
  }
  end();
}

void JsonStream::write_indented(std::string_view text) {
  // Only the layout puts newlines in nlohmann's text: a string's own are written "\n".
  const std::size_t columns = kIndent * closing_.size();
  for (std::size_t newline; (newline = text.find('\n')) != std::string_view::npos;) {
    out_.write(text.data(), static_cast<std::streamsize>(newline + 1));
    indent(columns);
    text.remove_prefix(newline + 1);
  }
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void JsonStream::finish() {
  if (!complete()) throw std::logic_error("JSON: the document is not complete");
  out_ << '\n';
}

Json& JsonTree::place(const std::string* key) {
  if (open_.empty()) return root_;
  Json& container = *open_.back();
  if (!key) {
    container.push_back(Json());
    return container.back();
  }
  if (container.contains(*key)) throw std::logic_error("JSON: the key \"" + *key + "\" twice");
  return container[*key];
}

void JsonTree::begin(bool object, const std::string* key) {
  Json& value = place(key);
  value = object ? Json::object() : Json::array();
  open_.push_back(&value);
}

Json JsonTree::take() {
  if (!complete()) throw std::logic_error("JSON: the document is not complete");
  return std::move(root_);
}

}  // namespace inertc
