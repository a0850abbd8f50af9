// Tables keyed by a number and a name, such as (step, finger) or (moment, camera):
// remembers the line of each key and refuses a key given twice, naming both lines.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "hoikit/io/base/csv.h"

namespace hoikit {

class NumberNameKeys {
 public:
  // Records (number, name) as the key of `row`. Throws Error(kBadInput) at
  // `number_column` of `row`, e.g. "step 3 of index given twice (first on line 8)",
  // when an earlier row gave the same key.
  void Read(const CsvTable& table, std::size_t row, std::string_view number_column,
            int number, const std::string& name);

  // For writers: false when the key was already added.
  bool Add(int number, const std::string& name) {
    return first_line_.emplace(std::make_pair(number, name), 0).second;
  }

 private:
  std::map<std::pair<int, std::string>, int> first_line_;  // key -> line (0: written)
};

}  // namespace hoikit
