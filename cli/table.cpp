#include "table.hpp"

#include <cstdio>
#include <iostream>

namespace quadsteer::cli {

std::string formatted(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

void print_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  std::cout << line << "\n";
}

void print_rule(std::size_t columns) {
  std::vector<std::string> rule{":---"};
  for (std::size_t i = 1; i < columns; ++i) rule.push_back("---:");
  print_row(rule);
}

void print_header(const std::vector<std::string>& header) {
  print_row(header);
  print_rule(header.size());
}

}  // namespace quadsteer::cli
