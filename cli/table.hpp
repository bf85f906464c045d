// The Markdown tables of `quadsteer bench` and `quadsteer bench-external`, and how their numbers are written.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace quadsteer::cli {

/// `value` through the printf `format` (one double conversion, such as "%.2f"), as every cell and label writes it.
std::string formatted(const char* format, double value);

/// Prints one table row to stdout: "| a | b |".
void print_row(const std::vector<std::string>& cells);

/// Prints the row under a header of `columns` columns: the first aligned left (names), the others right (numbers).
void print_rule(std::size_t columns);

/// Prints a table's header row and the rule under it.
void print_header(const std::vector<std::string>& header);

}  // namespace quadsteer::cli
