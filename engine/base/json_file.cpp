#include "engine/base/json_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "engine/base/error.h"
#include "engine/base/input_file.h"

namespace loci {

namespace {
JsonLimits& processJsonLimits() {
  static JsonLimits limits;
  return limits;
}
}  // namespace

const JsonLimits& defaultJsonLimits() { return processJsonLimits(); }
void setDefaultJsonLimits(const JsonLimits& limits) { processJsonLimits() = limits; }

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  return readJsonFile(path, what, defaultJsonLimits());
}

nlohmann::json readJsonFile(const std::string& path, const std::string& what, const JsonLimits& limits) {
  if (!std::ifstream(path)) throw FormatError(path, 0, "cannot open " + what);
  // The size is checked before the text is read (and again while reading, by
  // readRegularFile), so a huge file is refused without allocating for it.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > limits.maxFileBytes)
    throw FileError(path, what, "it has " + std::to_string(size) + " bytes, more than the limit of " +
                                    std::to_string(limits.maxFileBytes) + " (--max-json-bytes raises it)");
  return parseJsonText(readRegularFile(path, limits.maxFileBytes, what), path, what);
}

namespace {

// Follows the parser's events to find a key given twice in one object: nlohmann keeps
// the last, so a repeated "position" or evidence key would change the answer silently.
class DuplicateKeyCheck {
 public:
  bool operator()(int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        stack_.push_back(Frame{event == Event::object_start, "", 0, {}});
        break;
      case Event::key: {
        Frame& f = stack_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) throw DataError(path(), "key '" + f.key + "' is given twice");
        break;
      }
      case Event::object_end:
      case Event::array_end:
        stack_.pop_back();
        elementDone();
        break;
      case Event::value:
        elementDone();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object = false;
    std::string key;          // an object: the last key
    std::size_t index = 0;    // an array: the element being read
    std::set<std::string> keys;
  };
  void elementDone() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
  }
  std::string path() const {
    nlohmann::json::json_pointer p;
    for (const Frame& f : stack_) p = f.object ? p / f.key : p / f.index;
    return p.to_string();
  }

  std::vector<Frame> stack_;
};

// The byte at which a parse stops, for errors that do not carry it: a number too large
// for a double (1e400) is an out_of_range exception without a position, while the SAX
// interface reports the position of every error.
struct ErrorPosition : nlohmann::json_sax<nlohmann::json> {
  std::size_t byte = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception&) override {
    byte = position;
    return false;
  }
};

std::size_t lineOfByte(const std::string& text, std::size_t byte) {
  const std::size_t upto = std::min(byte, text.size());
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
}

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& name, const std::string& what) {
  try {
    return nlohmann::json::parse(text, DuplicateKeyCheck{});
  } catch (const DataError& e) {
    throw e.inFile(name);
  } catch (const nlohmann::json::parse_error& e) {
    throw FormatError(name, lineOfByte(text, e.byte), what + " is not valid JSON: " + e.what());
  } catch (const nlohmann::json::exception& e) {
    ErrorPosition at;
    nlohmann::json::sax_parse(text, &at);
    throw FormatError(name, lineOfByte(text, at.byte), what + " is not valid JSON: " + e.what());
  }
}

}  // namespace loci
