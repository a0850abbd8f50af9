#include "hoikit/io/base/csv_keys.h"

#include "hoikit/core/error.h"

namespace hoikit {

void NumberNameKeys::Read(const CsvTable& table, std::size_t row,
                          std::string_view number_column, int number,
                          const std::string& name) {
  const auto [it, inserted] =
      first_line_.emplace(std::make_pair(number, name), table.Line(row));
  if (!inserted) {
    ThrowBadInput(std::string(number_column) + " " + std::to_string(number) + " of " +
                      name + " given twice (first on line " +
                      std::to_string(it->second) + ")",
                  table.Where(row, number_column));
  }
}

}  // namespace hoikit
