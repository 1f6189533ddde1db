#include "dmptk/cli.hpp"

#include "dmptk/table.hpp"

#include <cstdio>
#include <getopt.h>
#include <iostream>
#include <new>

#ifndef DMPTK_VERSION
#define DMPTK_VERSION "unknown"
#endif

namespace dmptk::cli {

namespace {
std::string& name_storage() {
  static std::string name = "dmptk";
  return name;
}
}  // namespace

const std::string& tool_name() { return name_storage(); }

int run(const char* name, const std::function<int()>& body) {
  name_storage() = name;
  const std::string& tool = tool_name();
  try {
    return body();
  } catch (const Error& e) {
    std::cout.flush();
    std::string line = tool + ": " + e.what();
    if (e.kind() == ErrorKind::usage) line += " (try '" + tool + " --help')";
    // One line, whatever the message held.
    for (char& c : line)
      if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "%s\n", line.c_str());
    return static_cast<int>(e.kind());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", tool.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", tool.c_str(), e.what());
  }
  return 1;
}

void bad_option(int code, char** argv, const option* longs) {
  // A long option is named as typed; a short one by its letter.
  const char* arg = argv[optind - 1];
  std::string typed = arg ? arg : "";
  std::string shown;
  if (typed.starts_with("--"))
    shown = typed.substr(0, typed.find('='));
  else if (optopt > 0 && optopt < 128)
    shown = std::string("-") + static_cast<char>(optopt);
  else
    shown = typed;
  if (code == ':') throw_usage("option '" + shown + "' needs a value");
  if (shown.starts_with("--")) {
    const std::string name = shown.substr(2);
    std::vector<std::string> matches;
    for (const option* o = longs; o && o->name; ++o) {
      if (name == o->name) {
        if (o->has_arg == no_argument && typed.find('=') != std::string::npos)
          throw_usage("option '" + shown + "' takes no value");
        matches = {o->name};
        break;
      }
      if (std::string_view(o->name).starts_with(name)) matches.push_back(o->name);
    }
    if (matches.size() > 1) {
      std::string list;
      for (const auto& m : matches) list += (list.empty() ? "--" : ", --") + m;
      throw_usage("option '" + shown + "' is ambiguous (" + list + ")");
    }
  }
  throw_usage("unknown option '" + shown + "'");
}

std::string output_path(const char* text) {
  if (text == nullptr || *text == '\0') throw_usage("-o needs a file name");
  return text;
}

void print_version() { std::printf("%s (dmptk) %s\n", tool_name().c_str(), DMPTK_VERSION); }

double parse_double(std::string_view option, std::string_view text) {
  std::string why;
  auto v = parse_number(text, &why);
  if (!v) throw_usage(std::string(option) + ": " + why);
  return *v;
}

double parse_positive(std::string_view option, std::string_view text) {
  double v = parse_double(option, text);
  if (!(v > 0)) throw_usage(std::string(option) + " must be positive, not " + std::string(text));
  return v;
}

int parse_int(std::string_view option, std::string_view text, int min, int max) {
  double v = parse_double(option, text);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < min || v > max)
    throw_usage(std::string(option) + " must be a whole number from " + std::to_string(min) + " to " +
                std::to_string(max) + ", not " + std::string(text));
  return static_cast<int>(v);
}

std::vector<std::pair<std::string, double>> parse_assignments(std::string_view option, std::string_view text) {
  std::vector<std::pair<std::string, double>> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    std::string_view item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) throw_usage(std::string(option) + " takes NAME=VALUE, not '" + std::string(item) + "'");
    std::string name(item.substr(0, eq));
    if (!valid_name(name)) throw_usage(std::string(option) + ": '" + name + "' is not a valid name");
    out.emplace_back(name, parse_double(option, item.substr(eq + 1)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

int parse_choice(std::string_view option, std::string_view text, const std::vector<std::string_view>& choices) {
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i] == text) return static_cast<int>(i);
    if (i) list += '|';
    list += choices[i];
  }
  throw_usage(std::string(option) + " must be " + list + ", not '" + std::string(text) + "'");
}

void at(const std::string& where, const std::function<void()>& body) {
  try {
    body();
  } catch (const Error& e) {
    if (!e.where().empty()) throw;
    throw Error(where, e.message(), e.kind());
  }
}

std::string single_input(int argc, char** argv, int optind) {
  if (argc - optind > 1) throw_usage("only one input FILE may be given");
  return optind < argc ? argv[optind] : "-";
}

}  // namespace dmptk::cli
