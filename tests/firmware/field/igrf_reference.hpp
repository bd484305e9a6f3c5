// igrf_reference.hpp — an independent IGRF evaluation for the suites, in long double.
//
// Everything here is written from the model's definition, by another route than attsim/field/igrf.hpp:
// the coefficients are read from the data file's text (not the generated header) and interpolated per
// epoch here; the Schmidt functions come from the explicit sum of the Legendre polynomial and its m-th
// derivative (no recursion); the field is −∇V by fourth-order central differences of the potential in
// Earth-fixed Cartesian coordinates (no analytic derivative).
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace attsim::test {

/// The data file as text: rows (kind, n, m, values per model and the secular variation last).
struct IgrfFile {
  struct Row {
    char kind = 'g';              //!< 'g' or 'h'
    int n = 0, m = 0;             //!< degree, order
    std::vector<long double> v;   //!< [nT] per model, then [nT/yr] secular variation
    std::vector<std::string> text;  //!< the same values as the file writes them
  };
  std::vector<Row> rows;
  std::vector<unsigned char> bytes;  //!< the whole file

  bool load(const char* path) {
    std::FILE* f = std::fopen(path, "rb");
    if (f == nullptr) return false;
    int ch;
    while ((ch = std::fgetc(f)) != EOF) bytes.push_back(static_cast<unsigned char>(ch));
    std::fclose(f);
    std::string line;
    for (std::size_t i = 0; i <= bytes.size(); ++i) {
      if (i == bytes.size() || bytes[i] == '\n') {
        parse_line(line);
        line.clear();
      } else {
        line.push_back(static_cast<char>(bytes[i]));
      }
    }
    return !rows.empty();
  }

  void parse_line(const std::string& line) {
    if (line.size() < 2 || (line[0] != 'g' && line[0] != 'h') || line[1] != ' ') return;
    Row r;
    r.kind = line[0];
    std::size_t pos = 1;
    std::vector<std::string> words;
    while (pos < line.size()) {
      while (pos < line.size() && line[pos] == ' ') ++pos;
      std::size_t end = pos;
      while (end < line.size() && line[end] != ' ' && line[end] != '\r') ++end;
      if (end > pos) words.push_back(line.substr(pos, end - pos));
      pos = end + 1;
    }
    r.n = std::stoi(words[0]);
    r.m = std::stoi(words[1]);
    for (std::size_t k = 2; k < words.size(); ++k) {
      r.text.push_back(words[k]);
      r.v.push_back(std::strtold(words[k].c_str(), nullptr));
    }
    rows.push_back(r);
  }

  /// g (kind 'g') or h of (n, m) [nT] at the decimal year t, interpolated here.
  long double coefficient(char kind, int n, int m, long double t) const {
    for (const Row& r : rows) {
      if (r.kind != kind || r.n != n || r.m != m) continue;
      const std::size_t models = r.v.size() - 1;
      const long double last_year = 1900.0L + 5.0L * static_cast<long double>(models - 1);
      if (t >= last_year) return r.v[models - 1] + r.v[models] * (t - last_year);
      const long double x = (t - 1900.0L) / 5.0L;
      const std::size_t i = static_cast<std::size_t>(std::floor(x));
      return r.v[i] + (x - static_cast<long double>(i)) * (r.v[i + 1] - r.v[i]);
    }
    return 0.0L;  // h_n0
  }
};

/// n! for n = 0..26 [-]: the products 1·2·…·n, formed once.
inline long double factorial(int n) {
  static const std::array<long double, 27> table = [] {
    std::array<long double, 27> f{};
    f[0] = 1.0L;
    for (std::size_t i = 1; i < f.size(); ++i) f[i] = f[i - 1] * static_cast<long double>(i);
    return f;
  }();
  return table[static_cast<std::size_t>(n)];
}

/// x^k for k >= 0 by repeated multiplication (0^0 = 1).
inline long double power(long double x, int k) {
  long double p = 1.0L;
  for (int i = 0; i < k; ++i) p *= x;
  return p;
}

/// Schmidt semi-normalised P_n^m(cos θ) from P_n(x) = 2^-n Σ_k (−1)^k C(n,k) C(2n−2k,n) x^(n−2k):
/// P_n^m = sqrt((2 − δ_m0)(n−m)!/(n+m)!) sin^m θ d^m P_n / dx^m.
inline long double schmidt_legendre(int n, int m, long double x, long double sin_theta) {
  auto binom = [](int a, int b) { return factorial(a) / (factorial(b) * factorial(a - b)); };
  long double sum = 0.0L;
  for (int k = 0; 2 * k <= n - m; ++k) {
    const int p = n - 2 * k;  // power of x in P_n; after m derivatives: x^(p−m) times p!/(p−m)!
    const long double term = binom(n, k) * binom(2 * n - 2 * k, n) * factorial(p) / factorial(p - m) * power(x, p - m);
    sum += (k % 2 == 0) ? term : -term;
  }
  sum /= power(2.0L, n);
  const long double norm = std::sqrt((m == 0 ? 1.0L : 2.0L) * factorial(n - m) / factorial(n + m));
  return norm * power(sin_theta, m) * sum;
}

/// The IGRF of one epoch, truncated at a degree, evaluated by the definition.
class IgrfReference {
 public:
  /// The model of `year` [decimal year] to `degree`.
  IgrfReference(const IgrfFile& file, int degree, double year) : degree_(degree) {
    for (int n = 1; n <= degree; ++n) {
      for (int m = 0; m <= n; ++m) {
        g_[n][m] = file.coefficient('g', n, m, static_cast<long double>(year));
        h_[n][m] = m == 0 ? 0.0L : file.coefficient('h', n, m, static_cast<long double>(year));
      }
    }
  }

  /// V [nT m] at the Earth-fixed position (x, y, z) [m].
  long double potential(long double x, long double y, long double z) const {
    const long double r = std::sqrt(x * x + y * y + z * z);
    const long double rho = std::sqrt(x * x + y * y);
    const long double ct = z / r, st = rho / r, phi = std::atan2(y, x);
    long double cos_m[14], sin_m[14];
    for (int m = 0; m <= degree_; ++m) {
      cos_m[m] = std::cos(static_cast<long double>(m) * phi);
      sin_m[m] = std::sin(static_cast<long double>(m) * phi);
    }
    long double v = 0.0L;
    for (int n = 1; n <= degree_; ++n) {
      long double sn = 0.0L;
      for (int m = 0; m <= n; ++m) {
        sn += (g_[n][m] * cos_m[m] + h_[n][m] * sin_m[m]) * schmidt_legendre(n, m, ct, st);
      }
      v += power(kA / r, n + 1) * sn;
    }
    return kA * v;
  }

  /// B = −∇V [nT] (Earth-fixed) at p [m], by fourth-order central differences with step h [m].
  void field(const long double p[3], long double b[3], long double h = 300.0L) const {
    for (int i = 0; i < 3; ++i) {
      auto at = [&](long double d) {
        long double q[3] = {p[0], p[1], p[2]};
        q[i] += d;
        return potential(q[0], q[1], q[2]);
      };
      const long double d1 = at(h) - at(-h), d2 = at(2 * h) - at(-2 * h);
      b[i] = -(8.0L * d1 - d2) / (12.0L * h);
    }
  }

  long double g(int n, int m) const { return g_[n][m]; }
  long double h(int n, int m) const { return h_[n][m]; }

  static constexpr long double kA = 6371200.0L;  //!< [m] reference radius

 private:
  int degree_;
  long double g_[14][14] = {};
  long double h_[14][14] = {};
};

}  // namespace attsim::test
