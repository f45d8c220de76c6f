// A small JSON writer for the outputs (summary.json, geometry --json): objects, arrays, numbers
// written with full precision. A non-finite number is a bug upstream, so it throws rather than
// writing NaN.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pushbelt {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(double v);
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(std::size_t v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  // For measurements that may be undefined (a run that diverged before its first sample): a
  // non-finite number is written as null.
  JsonWriter& measurement(std::string_view k, double v);
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }
  // The finished text, with a trailing newline.
  std::string str() const { return out_ + "\n"; }

 private:
  void separate();
  JsonWriter& close(char bracket);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

std::string json_escape(std::string_view s);

}  // namespace pushbelt
