// One part of the HTML report's data (html_session_data.h): its value, or why it is
// absent (a missing file with a hint, or the reader's message naming the file).
#pragma once

#include <optional>
#include <string>

namespace hoikit {

template <class T>
struct ReportPart {
  std::optional<T> value;
  std::string absent;  // why `value` is empty (missing file or its reader's error)

  explicit operator bool() const { return value.has_value(); }
  const T& operator*() const { return *value; }
  const T* operator->() const { return &*value; }
};

}  // namespace hoikit
