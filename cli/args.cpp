#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace quadsteer::cli {

namespace {

const OptionSpec* find_option(const CommandSpec& spec, const std::string& name) {
  for (const OptionSpec& o : spec.options)
    if (o.name == name) return &o;
  return nullptr;
}

}  // namespace

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> Args::number(const std::string& name) const {
  auto text = value(name);
  if (!text) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text->c_str(), &end);
  if (text->empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw UsageError("--" + name + ": expected a finite number, got '" + *text + "'");
  return v;
}

std::optional<int> Args::integer(const std::string& name) const {
  auto v = number(name);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || std::abs(*v) > 1e9)
    throw UsageError("--" + name + ": expected an integer, got '" + *value(name) + "'");
  return static_cast<int>(*v);
}

Args Args::parse(const CommandSpec& spec, int argc, char** argv, int first) {
  Args args;
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      args.flags_["help"] = true;
      continue;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), inline_value;
      const bool has_inline = name.find('=') != std::string::npos;
      if (has_inline) {
        inline_value = name.substr(name.find('=') + 1);
        name = name.substr(0, name.find('='));
      }
      const OptionSpec* opt = find_option(spec, name);
      if (!opt) throw UsageError("unknown option --" + name + " for '" + spec.name + "'");
      if (opt->value_name.empty()) {
        if (has_inline) throw UsageError("--" + name + " takes no value");
        args.flags_[name] = true;
      } else if (has_inline) {
        args.values_[name] = inline_value;
      } else {
        if (i + 1 >= argc) throw UsageError("--" + name + " needs a value (" + opt->value_name + ")");
        args.values_[name] = argv[++i];
      }
      continue;
    }
    args.positional.push_back(a);
  }
  if (args.flag("help")) return args;
  const int n = static_cast<int>(args.positional.size());
  if (n < spec.min_positional) throw UsageError("missing argument; usage: " + spec.usage);
  if (spec.max_positional >= 0 && n > spec.max_positional)
    throw UsageError("unexpected argument '" + args.positional[spec.max_positional] + "'; usage: " + spec.usage);
  return args;
}

std::string help_text(const CommandSpec& spec) {
  std::ostringstream out;
  out << "usage: " << spec.usage << "\n\n" << spec.summary << "\n";
  if (!spec.options.empty()) {
    out << "\noptions:\n";
    for (const OptionSpec& o : spec.options) {
      std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
      if (left.size() < 26) left.resize(26, ' ');
      else left += "\n" + std::string(26, ' ');
      out << left << o.help << "\n";
    }
  }
  out << "  --help                  show this help\n";
  return out.str();
}

}  // namespace quadsteer::cli
