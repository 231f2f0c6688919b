// The exact sum of doubles, whatever their order: each addend is added exactly into a wide
// fixed-point integer (32-bit digits in 64-bit words, covering every finite double), so the
// result depends only on the set of addends. The sums a run reports (plastic work, heat across
// interfaces, the Rayleigh quotient of the step limit) are spread over ranks in an order that
// depends on the decomposition; summed here, and the ranks' digits added as integers, they are
// the same to the bit on any number of ranks.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mps {

class ExactSum {
 public:
  // digit k weighs 2^(32 k - BIAS): the smallest subnormal is 2^-1074, the largest double's top
  // bit 2^1023; two spare digits take the carries and the sign
  static constexpr int DIGITS = 68, BIAS = 1074;
  // the words a reduction adds: the digits, then the count of non-finite addends
  static constexpr int WORDS = DIGITS + 1;

  void add(double x)
  {
    uint64_t bits;
    std::memcpy(&bits, &x, sizeof(bits));
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    if (biased == 0x7ff) {
      word[DIGITS]++;
      return;
    }
    uint64_t m = bits & ((uint64_t(1) << 52) - 1);
    if (biased > 0) m |= uint64_t(1) << 52;
    if (m == 0) return;
    const int pos = (biased > 0 ? biased - 1 : 0); // exponent of m's unit, plus BIAS
    const int k = pos >> 5, s = pos & 31;
    const unsigned __int128 v = static_cast<unsigned __int128>(m) << s;
    const int64_t sign = (bits >> 63) ? -1 : 1;
    word[k] += sign * static_cast<int64_t>(static_cast<uint64_t>(v) & 0xffffffffu);
    word[k + 1] += sign * static_cast<int64_t>(static_cast<uint64_t>(v >> 32) & 0xffffffffu);
    word[k + 2] += sign * static_cast<int64_t>(static_cast<uint64_t>(v >> 64));
    if (++pending == (1 << 30)) normalise();
  }
  ExactSum &operator+=(double x)
  {
    add(x);
    return *this;
  }
  // another sum's addends, exactly (both normalised first, so no digit overflows)
  ExactSum &operator+=(ExactSum other)
  {
    normalise();
    other.normalise();
    for (int k = 0; k < WORDS; k++) word[k] += other.word[k];
    return *this;
  }

  // every digit but the last in [0, 2^32): the representation of a value is then unique
  void normalise()
  {
    for (int k = 0; k + 1 < DIGITS; k++) {
      const int64_t carry = floor_shift(word[k]);
      word[k] -= carry * BASE;
      word[k + 1] += carry;
    }
    pending = 0;
  }

  // the words, to add those of other ranks to (normalised first, so no sum of up to 2^31 of
  // them overflows), and to write to or read from a restart file
  std::array<int64_t, WORDS> &words()
  {
    normalise();
    return word;
  }
  void clear() { *this = ExactSum(); }

  // the sum, rounded to a double (NaN if an addend was not finite)
  double value() const
  {
    ExactSum t = *this;
    t.normalise();
    if (t.word[DIGITS] != 0) return NAN;
    double sign = 1.0;
    if (t.word[DIGITS - 1] < 0) { // negative: the digits of minus the sum
      for (int k = 0; k < DIGITS; k++) t.word[k] = -t.word[k];
      t.normalise();
      sign = -1.0;
    }
    int top = DIGITS - 1;
    while (top > 0 && t.word[top] == 0) top--;
    double r = 0.0;
    for (int k = top; k >= 0 && k >= top - 2; k--)
      r += std::ldexp(static_cast<double>(t.word[k]), 32 * k - BIAS);
    return sign * r;
  }

 private:
  static constexpr int64_t BASE = int64_t(1) << 32;
  static int64_t floor_shift(int64_t x) { return x >= 0 ? x / BASE : -((-x + BASE - 1) / BASE); }
  std::array<int64_t, WORDS> word{};
  int pending = 0;
};

} // namespace mps
