#pragma once
// The median filter paper 003 runs on the SLAM map before frontier
// detection (Sec. 4.2.2): it removes isolated open specks in unknown space
// and fills the small unknown holes between diverging beams.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/exploration/classified_grid.hpp"

namespace travkit::exploration {

namespace detail {

inline constexpr std::uint64_t kBytes01 = 0x0101010101010101ull;

[[nodiscard]] inline std::uint64_t load8(const std::uint8_t* p) noexcept {
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  return w;
}
inline void store8(std::uint8_t* p, std::uint64_t w) noexcept { std::memcpy(p, &w, sizeof w); }

/// Eight 3 x 3 medians at once from eight packed window sums (one byte each:
/// open count in the low nibble, occupied count in the high one, each <= 9)
/// and the eight centre cells: byte-wise, no carry crosses a byte.
[[nodiscard]] inline std::uint64_t median9_bytes(std::uint64_t sums, std::uint64_t centres) noexcept {
  // A count c <= 9 is >= 5 exactly when c + 3 has bit 3 set.
  const std::uint64_t open5 = ((sums & (0x0F * kBytes01)) + 3 * kBytes01) & (0x08 * kBytes01);
  const std::uint64_t occupied5 = (((sums >> 4) & (0x0F * kBytes01)) + 3 * kBytes01) & (0x08 * kBytes01);
  const std::uint64_t median = (open5 >> 3) | (occupied5 << 1);  // 0x01 open, 0x10 occupied
  const std::uint64_t raw_occupied = centres & (0x10 * kBytes01);
  return raw_occupied | (median & ~(raw_occupied >> 4));
}

}  // namespace detail

/// A size x size median over the classes ordered open < unknown < occupied
/// (their probabilities), with three rules that make it fit for frontiers:
/// - With three classes the median needs no sorting: with m = (size^2 - 1) / 2
///   it is open when more than m cells are open, occupied when more than m
///   are occupied, else unknown. Both counts come from one packed sum per
///   window (CellClass keeps open in the low bits and occupied in the high
///   ones), column sums first and then row sums, so the cost per cell does
///   not depend on what the map holds and the loops vectorise.
/// - Cells occupied in the input stay occupied. Scan insertion draws walls
///   one cell thick; a plain median would erase them, and the open cells in
///   front of a wall with unknown space behind it would then see "unknown"
///   and turn into false frontiers along every wall.
/// - The border is replicated: cells outside the grid take the value of the
///   nearest cell inside, so a map that is open up to its edge stays open.
/// Buffers are kept between calls; a call allocates only when rows grow.
class MedianFilter {
 public:
  /// \throw travkit::Error unless size is odd and in [1, 15] (a 15 x 15
  ///        window is the most one 8-bit count per class can hold).
  explicit MedianFilter(int size = 3) : size_(size) {
    if (!(size >= 1 && size <= 15 && size % 2 == 1)) {
      travkit::detail::throw_error("MedianFilter: size = ", size, " must be odd and in [1, 15]");
    }
  }

  [[nodiscard]] int size() const noexcept { return size_; }
  [[nodiscard]] int radius() const noexcept { return size_ / 2; }

  /// Filters the whole grid; `out` takes in's geometry. `out` must be
  /// another grid than `in`: the filter reads neighbours it has already
  /// written otherwise.
  /// \throw travkit::Error when `in` and `out` are the same grid.
  void apply(const ClassifiedGrid& in, ClassifiedGrid& out) {
    if (&in == &out) travkit::detail::throw_error("MedianFilter::apply: in and out must be different grids");
    if (!out.same_geometry(in)) out.reset(in.width(), in.height(), in.resolution(), in.origin());
    apply(in, CellWindow::whole(in.width(), in.height()), out);
  }

  /// Writes the filtered cells of `window` (clipped) into `out`, reading the
  /// input up to radius() cells around it: after the input changed in a
  /// window W, apply(in, W.grown(radius()), out) brings `out` up to date.
  /// \throw travkit::Error unless out.same_geometry(in) and out is not in.
  void apply(const ClassifiedGrid& in, const CellWindow& window, ClassifiedGrid& out) {
    if (&in == &out) travkit::detail::throw_error("MedianFilter::apply: in and out must be different grids");
    if (!out.same_geometry(in)) {
      travkit::detail::throw_error("MedianFilter::apply: out grid ", out.width(), " x ", out.height(),
                                   " must have the input's geometry, ", in.width(), " x ", in.height());
    }
    if (size_ == 3) {
      run<std::uint8_t, 4, 3>(in, window, out);  // 9 cells: both counts fit in one byte
    } else {
      run<std::uint16_t, 8, 0>(in, window, out);
    }
  }

 private:
  /// Acc holds a packed window sum: open count in the low bits, occupied
  /// count from bit kShift. kFixedSize > 0 unrolls the row sum for that size.
  template <class Acc, int kShift, int kFixedSize>
  void run(const ClassifiedGrid& in, const CellWindow& window, ClassifiedGrid& out) {
    const CellWindow w = window.clipped(in.width(), in.height());
    if (w.empty()) return;
    const int r = radius();
    const int width = in.width(), height = in.height();
    const int first = w.i_begin - r, last = w.i_end + r;  // padded columns [first, last)
    std::vector<Acc>& sums = column_sums<Acc>();
    sums.resize(std::size_t(last - first));
    const Acc majority = static_cast<Acc>((size_ * size_ - 1) / 2);
    const Acc low_mask = static_cast<Acc>((1 << kShift) - 1);
    const auto* cells = reinterpret_cast<const std::uint8_t*>(in.data());
    auto* result = reinterpret_cast<std::uint8_t*>(out.data());
    const int i_lo = std::max(first, 0), i_hi = std::min(last, width);
    for (int j = w.j_begin; j < w.j_end; ++j) {
      // Column sums over rows j - r .. j + r, rows clamped into the grid.
      Acc* s = sums.data() + (i_lo - first);
      const int n = i_hi - i_lo;
      std::fill(s, s + n, Acc(0));
      for (int dj = -r; dj <= r; ++dj) {
        const std::uint8_t* row = cells + std::size_t(std::clamp(j + dj, 0, height - 1)) * std::size_t(width) +
                                  std::size_t(i_lo);
        int k = 0;
        if constexpr (sizeof(Acc) == 1) {
          // Byte sums, eight cells per 64-bit add (no loop here needs the vectoriser).
          auto* s8 = reinterpret_cast<std::uint8_t*>(s);
          for (; k + 8 <= n; k += 8) detail::store8(s8 + k, detail::load8(s8 + k) + detail::load8(row + k));
        }
        for (; k < n; ++k) {
          const unsigned c = row[k];
          s[k] = static_cast<Acc>(s[k] + ((c & 15u) | ((c >> 4) << kShift)));
        }
      }
      // Replicated border columns.
      for (int t = first; t < i_lo; ++t) sums[std::size_t(t - first)] = sums[std::size_t(i_lo - first)];
      for (int t = i_hi; t < last; ++t) sums[std::size_t(t - first)] = sums[std::size_t(i_hi - 1 - first)];

      const std::uint8_t* centre = cells + std::size_t(j) * std::size_t(width);
      std::uint8_t* dst = result + std::size_t(j) * std::size_t(width);
      const Acc* base = sums.data();  // base[i - first] is the column sum of column i
      const auto decide = [&](Acc total, std::uint8_t raw) {
        const Acc open = static_cast<Acc>(total & low_mask);
        const Acc occupied = static_cast<Acc>(total >> kShift);
        const std::uint8_t median = open > majority ? std::uint8_t(CellClass::kOpen)
                                    : occupied > majority ? std::uint8_t(CellClass::kOccupied)
                                                          : std::uint8_t(CellClass::kUnknown);
        return raw == std::uint8_t(CellClass::kOccupied) ? raw : median;
      };
      if constexpr (kFixedSize == 3) {
        int i = w.i_begin;
        const auto* b8 = reinterpret_cast<const std::uint8_t*>(base);
        for (; i + 8 <= w.i_end; i += 8) {
          const int t = i - first;
          const std::uint64_t total = detail::load8(b8 + t - 1) + detail::load8(b8 + t) + detail::load8(b8 + t + 1);
          detail::store8(dst + i, detail::median9_bytes(total, detail::load8(centre + i)));
        }
        for (; i < w.i_end; ++i) {
          const int t = i - first;
          dst[i] = decide(static_cast<Acc>(base[t - 1] + base[t] + base[t + 1]), centre[i]);
        }
      } else {
        Acc total = 0;
        for (int t = 0; t <= 2 * r; ++t) total = static_cast<Acc>(total + base[t]);
        for (int i = w.i_begin; i < w.i_end; ++i) {
          dst[i] = decide(total, centre[i]);
          if (i + 1 < w.i_end) total = static_cast<Acc>(total + base[i + r + 1 - first] - base[i - r - first]);
        }
      }
    }
  }

  template <class Acc>
  std::vector<Acc>& column_sums() {
    if constexpr (sizeof(Acc) == 1) {
      return sums8_;
    } else {
      return sums16_;
    }
  }

  int size_;
  std::vector<std::uint8_t> sums8_;
  std::vector<std::uint16_t> sums16_;
};

}  // namespace travkit::exploration
