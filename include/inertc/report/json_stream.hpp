#pragma once
/// \file json_stream.hpp
/// A JSON document produced member by member and element by element into a sink, so that the
/// `--json` file of a large network is written as it is made instead of held whole: JsonStream
/// writes each piece to a stream as it comes (through a buffer of 64 KiB), in exactly the bytes of
/// nlohmann's `dump(2)` of the whole document (two-space indentation, `": "` after a key, the
/// library's numbers and string escapes, UTF-8 as is); JsonTree builds the same document in memory,
/// for the HTML page and the tests that look into it. One assembly (results_json and
/// write_results_json in json_writer.hpp) feeds either.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace inertc {

using Json = nlohmann::ordered_json;

/// Where a document goes as it is produced. Containers are opened and closed in nesting order;
/// inside an object every value is preceded by its key (key(), or the overloads taking one),
/// inside an array or as the document itself none is. Keys come in the order the document
/// shows them, each once. A misuse (a key missing or out of place, a container closed that is
/// not open, a second document) throws std::logic_error: a bug, not a deck's error.
class JsonSink {
 public:
  JsonSink() = default;
  JsonSink(const JsonSink&) = delete;
  JsonSink& operator=(const JsonSink&) = delete;
  virtual ~JsonSink() = default;

  /// The key of the next value, which goes into the object open.
  void key(std::string_view key);

  /// An object or an array opened as the next value.
  void open_object() { open(true); }
  void open_array() { open(false); }
  void open_object(std::string_view key) {
    this->key(key);
    open(true);
  }
  void open_array(std::string_view key) {
    this->key(key);
    open(false);
  }
  /// A value made whole (small: one row, one count) as the next value.
  void put(const Json& value) { add(value, next_key()); }
  void put(Json&& value) { add(std::move(value), next_key()); }
  void put(std::string_view key, const Json& value) {
    this->key(key);
    put(value);
  }
  void put(std::string_view key, Json&& value) {
    this->key(key);
    put(std::move(value));
  }
  /// Closes the container opened last.
  void close();

  /// Whether the document is complete: one value, every container closed.
  [[nodiscard]] bool complete() const { return done_ && open_.empty(); }

 protected:
  /// What each sink does; `key` is null outside an object.
  virtual void begin(bool object, const std::string* key) = 0;
  virtual void add(const Json& value, const std::string* key) = 0;
  virtual void add(Json&& value, const std::string* key) = 0;
  virtual void end() = 0;

 private:
  void open(bool object);
  const std::string* next_key();  // checks the key against the container open, and clears it

  std::string key_;
  bool has_key_ = false;
  bool done_ = false;       // the document's value has begun
  std::vector<bool> open_;  // the containers open, outermost first: true for an object
};

/// Writes the document to `out` as it comes: what is put is written within the next 64 KiB of
/// text (one write for many small pieces) and not kept. A value put that is itself large (more
/// than a few dozen values in all) is written piece by piece in turn, so that no piece's text
/// is large either. finish() ends the document with the newline that write_json() writes.
class JsonStream final : public JsonSink {
 public:
  explicit JsonStream(std::ostream& out) : out_(out) {}
  JsonStream(const JsonStream&) = delete;
  JsonStream& operator=(const JsonStream&) = delete;
  /// Writes what is still buffered, as the stream's own writes would have by then.
  ~JsonStream() override;

  /// The final newline; throws std::logic_error when the document is not complete.
  void finish();

 protected:
  void begin(bool object, const std::string* key) override;
  void add(const Json& value, const std::string* key) override;
  void add(Json&& value, const std::string* key) override {
    add(static_cast<const Json&>(value), key);
  }
  void end() override;

 private:
  void separate(const std::string* key);  // the comma, newline, indentation and key before a value
  void write_value(const Json& value);
  void indent(std::size_t columns);
  void flush_if_full();
  void flush();

  std::ostream& out_;
  // The text not yet written: many small pieces go to `out_` as one write. The serializer is
  // nlohmann's own, the one dump() makes, kept for the document and writing into `buffer_` at
  // the depth open, so that a row's text is neither a string of its own nor indented again.
  std::string buffer_;
  nlohmann::detail::serializer<Json> serializer_{
      nlohmann::detail::output_adapter<char, std::string>(buffer_), ' '};
  std::vector<char> closing_;  // of the containers open
  std::vector<bool> empty_;    // whether each has a value yet
};

/// Builds the document in memory; take() gives it once complete.
class JsonTree final : public JsonSink {
 public:
  /// The document; throws std::logic_error when it is not complete.
  [[nodiscard]] Json take();

 protected:
  void begin(bool object, const std::string* key) override;
  void add(const Json& value, const std::string* key) override { place(key) = value; }
  void add(Json&& value, const std::string* key) override { place(key) = std::move(value); }
  void end() override { open_.pop_back(); }

 private:
  Json& place(const std::string* key);  // where the next value goes

  Json root_;
  std::vector<Json*> open_;
};

}  // namespace inertc
