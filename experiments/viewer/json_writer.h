#pragma once

#include <string>
#include <vector>

namespace slung::experiments {

/// Minimal JSON text builder for the page data of `slung view`. Keys and
/// values are appended in order; commas are inserted automatically. Strings
/// escape '<' as \u003c so the text can sit inside an HTML <script> element.
/// Non-finite numbers are written as null.
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(const std::string& key);
  JsonWriter& String(const std::string& value);
  /// `significant` digits (%.*g).
  JsonWriter& Number(double value, int significant = 6);
  JsonWriter& Null();
  /// A flat array of numbers.
  JsonWriter& Numbers(const std::vector<double>& values, int significant = 6);

  const std::string& text() const { return text_; }

 private:
  void Separate();
  std::string text_;
  std::vector<bool> first_;  ///< per open container: no element written yet.
  bool after_key_ = false;
};

}  // namespace slung::experiments
