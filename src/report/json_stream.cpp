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

// What the buffer holds before it is written out.
constexpr std::size_t kBufferBytes = std::size_t{1} << 16;

// Keys that nlohmann writes as they are (no byte it escapes), the common case, need no dump.
bool plain_key(std::string_view key) {
  for (const char c : key) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x80 || c == '"' || c == '\\') return false;
  }
  return true;
}

}  // namespace

JsonStream::~JsonStream() {
  try {
    flush();
  } catch (...) {  // a stream that throws on failure: its state says so, a destructor must not
  }
}

void JsonStream::flush() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

void JsonStream::flush_if_full() {
  if (buffer_.size() >= kBufferBytes) flush();
}

void JsonStream::indent(std::size_t columns) {
  buffer_.append(columns, ' ');
}

void JsonStream::separate(const std::string* key) {
  if (closing_.empty()) return;  // the document itself
  buffer_.append(empty_.back() ? "\n" : ",\n");
  empty_.back() = false;
  indent(kIndent * closing_.size());
  if (!key) return;
  if (plain_key(*key)) {
    buffer_ += '"';
    buffer_ += *key;
    buffer_ += '"';
  } else {
    serializer_.dump(Json(*key), false, false, 0);
  }
  buffer_.append(": ");
}

void JsonStream::begin(bool object, const std::string* key) {
  separate(key);
  buffer_ += object ? '{' : '[';
  closing_.push_back(object ? '}' : ']');
  empty_.push_back(true);
}

void JsonStream::end() {
  const char closing = closing_.back();
  const bool empty = empty_.back();
  closing_.pop_back();
  empty_.pop_back();
  if (!empty) {
    buffer_ += '\n';
    indent(kIndent * closing_.size());
  }
  buffer_ += closing;
  flush_if_full();
}

void JsonStream::add(const Json& value, const std::string* key) {
  separate(key);
  write_value(value);
}

void JsonStream::write_value(const Json& value) {
  std::size_t budget = kPieceValues;
  if (!value.is_structured() || !more_values_than(value, budget)) {
    // dump(2)'s text with every line after the first indented to the depth open.
    serializer_.dump(value, true, false, static_cast<unsigned>(kIndent),
                     static_cast<unsigned>(kIndent * closing_.size()));
    flush_if_full();
    return;
  }
  const bool object = value.is_object();
  buffer_ += object ? '{' : '[';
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

void JsonStream::finish() {
  if (!complete()) throw std::logic_error("JSON: the document is not complete");
  buffer_ += '\n';
  flush();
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
