// table-diff EXPECTED ACTUAL [--rel R] [--abs A]: compares two texts line by line;
// comma-separated fields that both parse as numbers are equal within
// |a - e| <= A + R |e| (defaults R = 1e-9, A = 1e-12), all else must match exactly.
// Exit 0 if equal; else 1 and the first difference on stderr.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> lines_of(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "table-diff: cannot open %s\n", path);
    std::exit(2);
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    std::size_t c = s.find(',', start);
    out.push_back(s.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) return out;
    start = c + 1;
  }
}

bool number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: table-diff EXPECTED ACTUAL [--rel R] [--abs A]\n");
    return 2;
  }
  double rel = 1e-9, tol = 1e-12;
  for (int i = 3; i + 1 < argc; i += 2) {
    std::string o = argv[i];
    if (o == "--rel")
      rel = std::atof(argv[i + 1]);
    else if (o == "--abs")
      tol = std::atof(argv[i + 1]);
  }
  const auto expected = lines_of(argv[1]), actual = lines_of(argv[2]);
  const std::size_t n = std::max(expected.size(), actual.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= expected.size() || i >= actual.size()) {
      std::fprintf(stderr, "table-diff: line %zu: %s has no such line\n", i + 1,
                   i >= expected.size() ? "expected" : "actual");
      return 1;
    }
    if (expected[i] == actual[i]) continue;
    const auto e = split(expected[i]), a = split(actual[i]);
    bool same = e.size() == a.size();
    for (std::size_t j = 0; same && j < e.size(); ++j) {
      double x, y;
      if (e[j] == a[j]) continue;
      same = number(e[j], x) && number(a[j], y) && std::abs(y - x) <= tol + rel * std::abs(x);
    }
    if (!same) {
      std::fprintf(stderr, "table-diff: line %zu differs\n  expected: %.200s\n  actual:   %.200s\n",
                   i + 1, expected[i].c_str(), actual[i].c_str());
      return 1;
    }
  }
  return 0;
}
