// mps_period: dominant period of a uniformly sampled time series "t y" (fix print or fix
// ave/time output): mean removed, Hann window, zero-padded real FFT, parabolic interpolation of
// the log-magnitude around the largest peak. Exit status: 0 found, 1 no peak, 2 usage or input
// error.

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

const char *const kUsage =
    "usage: mps_period [--column K] [--tmin T] [--value] FILE   (FILE - reads stdin)\n"
    "  --column K   column holding y, counted from 1 (default 2; t is 1)\n"
    "  --tmin T     ignore samples with t < T\n"
    "  --value      print only the period (for LAMMPS file variables)\n"
    "prints: period <T> frequency <f> samples <n>\n";

// Sample spacings may differ from the mean spacing by this much (relative) before the series
// counts as non-uniform.
constexpr double kSpacingTolerance = 1e-6;
constexpr size_t kPadding = 8;
constexpr double kPi = 3.14159265358979323846;

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Series {
  std::vector<double> t, y;
  std::vector<int> line; // source line of each sample, for error messages
};

double to_double(const std::string &text, const std::string &what)
{
  char *end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(what + ": not a finite number: '" + text + "'");
  return v;
}

Series read_series(std::istream &in, const std::string &name, size_t column, double tmin)
{
  Series s;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty() || f[0][0] == '#') continue;
    std::string where = name + ":" + std::to_string(lineno);
    if (f.size() < column)
      throw InputError(where + ": " + std::to_string(f.size()) + " columns, need " +
                       std::to_string(column));
    double t = to_double(f[0], where);
    if (t < tmin) continue;
    s.t.push_back(t);
    s.y.push_back(to_double(f[column - 1], where));
    s.line.push_back(lineno);
  }
  return s;
}

double check_uniform(const Series &s, const std::string &name)
{
  const size_t n = s.t.size();
  if (n < 4) throw InputError(name + ": " + std::to_string(n) + " samples, need at least 4");
  const double dt = (s.t.back() - s.t.front()) / static_cast<double>(n - 1);
  if (!(dt > 0)) throw InputError(name + ": time does not increase");
  for (size_t i = 1; i < n; ++i) {
    double step = s.t[i] - s.t[i - 1];
    if (std::fabs(step - dt) > kSpacingTolerance * dt) {
      char msg[160];
      std::snprintf(msg, sizeof msg, ":%d: spacing %.10g differs from the mean spacing %.10g",
                    s.line[i], step, dt);
      throw InputError(name + msg + " (sampling must be uniform)");
    }
  }
  return dt;
}

// Returns the peak frequency, or a negative value if the spectrum has no peak.
double dominant_frequency(const std::vector<double> &y, double dt)
{
  const size_t n = y.size();
  size_t nfft = 1;
  while (nfft < kPadding * n) nfft *= 2;

  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> in(nfft, 0.0);
  for (size_t i = 0; i < n; ++i) {
    double w = 0.5 * (1.0 - std::cos(2.0 * kPi * static_cast<double>(i) / (n - 1)));
    in[i] = w * (y[i] - mean);
  }
  std::vector<std::complex<double>> out(nfft / 2 + 1);
  fftw_plan plan =
      fftw_plan_dft_r2c_1d(static_cast<int>(nfft), in.data(),
                           reinterpret_cast<fftw_complex *>(out.data()), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);

  // A peak is a local maximum; bins 0 and 1 hold what is left of the mean.
  size_t peak = 0;
  for (size_t k = 2; k + 1 < out.size(); ++k) {
    double m = std::abs(out[k]);
    if (m > 0 && m >= std::abs(out[k - 1]) && m > std::abs(out[k + 1]) &&
        (peak == 0 || m > std::abs(out[peak])))
      peak = k;
  }
  if (peak == 0) return -1;

  double a = std::log(std::abs(out[peak - 1])), b = std::log(std::abs(out[peak])),
         c = std::log(std::abs(out[peak + 1]));
  double curvature = a - 2 * b + c;
  // A zero neighbour (log = -inf) or a flat top leaves the bin centre as the best estimate.
  double shift = std::isfinite(curvature) && curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
  return (static_cast<double>(peak) + shift) / (static_cast<double>(nfft) * dt);
}

int run(int argc, char **argv)
{
  size_t column = 2;
  double tmin = -INFINITY;
  bool value_only = false; // print the bare period, for LAMMPS file-style variables
  std::string file;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&]() {
      if (i + 1 >= argc) throw InputError(arg + ": missing value");
      return std::string(argv[++i]);
    };
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--column") {
      double k = to_double(value(), arg);
      if (k < 2 || k != std::floor(k)) throw InputError("--column: expected an integer >= 2");
      column = static_cast<size_t>(k);
    } else if (arg == "--tmin") {
      tmin = to_double(value(), arg);
    } else if (arg == "--value") {
      value_only = true;
    } else if (arg.size() > 1 && arg[0] == '-') {
      throw InputError("unknown option " + arg);
    } else if (file.empty()) {
      file = arg;
    } else {
      throw InputError("expected one input file");
    }
  }
  if (file.empty()) throw InputError("no input file");

  Series s;
  if (file == "-") {
    s = read_series(std::cin, "<stdin>", column, tmin);
  } else {
    std::ifstream in(file);
    if (!in) throw InputError(file + ": cannot open");
    s = read_series(in, file, column, tmin);
  }
  const double dt = check_uniform(s, file);
  const double f = dominant_frequency(s.y, dt);
  if (f <= 0) {
    std::fprintf(stderr, "mps_period: %s: no spectral peak (constant signal?)\n", file.c_str());
    return 1;
  }
  if (value_only)
    std::printf("%.10g\n", 1.0 / f);
  else
    std::printf("period %.10g frequency %.10g samples %zu\n", 1.0 / f, f, s.y.size());
  return 0;
}

} // namespace

int main(int argc, char **argv)
{
  try {
    return run(argc, argv);
  } catch (const InputError &e) {
    std::fprintf(stderr, "mps_period: error: %s\n", e.what());
    if (argc < 2) std::fputs(kUsage, stderr);
    return 2;
  }
}
