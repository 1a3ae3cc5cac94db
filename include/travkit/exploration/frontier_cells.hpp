#pragma once
// Frontier cells (paper 003 Sec. 4.2.1, Fig. 4.2): open cells with an
// unknown cell among their 8 neighbours, the border between what the robot
// has seen free and what it has not seen yet.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "travkit/exploration/classified_grid.hpp"

namespace travkit::exploration {

/// Writes 1 for every frontier cell of `window` (clipped) and 0 for every
/// other cell of it into `mask`, a row-major buffer of grid.size() bytes;
/// cells outside the window are left alone. Cells outside the grid are not
/// unknown: they can never be observed, so a map open up to its edge has no
/// frontier there. Row by row and branch-free, eight cells per 64-bit word
/// (column flags "unknown above, here or below", then an OR of three
/// neighbouring columns), which needs no auto-vectoriser. A frontier cell in
/// window W depends on the grid inside W.grown(1).
inline void mark_frontier_cells(const ClassifiedGrid& grid, const CellWindow& window, std::uint8_t* mask,
                                std::vector<std::uint8_t>& row_flags) {
  const CellWindow w = window.clipped(grid.width(), grid.height());
  if (w.empty()) return;
  const int width = grid.width(), height = grid.height();
  // Columns [lo, hi) of the vertical minima: the window plus one each side, inside the grid.
  const int lo = std::max(w.i_begin - 1, 0), hi = std::min(w.i_end + 1, width);
  row_flags.resize(std::size_t(hi - lo) + 2);
  std::uint8_t* flags = row_flags.data() + 1;  // flags of column i at flags[i - lo], one spare slot each side
  const auto* cells = reinterpret_cast<const std::uint8_t*>(grid.data());
  constexpr std::uint64_t kOnes = 0x0101010101010101ull;
  const auto load = [](const std::uint8_t* p) {
    std::uint64_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  // Byte-wise "is unknown" (1) of eight cells: the classes are 0, 1 and 16,
  // so a byte is non-zero exactly when bit 0 or bit 4 is set.
  const auto unknown8 = [](std::uint64_t v) { return ((v | (v >> 4)) & kOnes) ^ kOnes; };
  const auto unknown1 = [](std::uint8_t v) { return static_cast<std::uint8_t>(v == 0 ? 1 : 0); };
  for (int j = w.j_begin; j < w.j_end; ++j) {
    // A row outside the grid is replaced by row j itself: the centre row's
    // cells add no unknown that is not already a neighbour.
    const std::uint8_t* cur = cells + std::size_t(j) * std::size_t(width);
    const std::uint8_t* up = j + 1 < height ? cur + width : cur;
    const std::uint8_t* down = j > 0 ? cur - width : cur;
    // Column flags: 1 where the cell, or the one above or below, is unknown.
    int i = lo;
    for (; i + 8 <= hi; i += 8) {
      const std::uint64_t u = unknown8(load(cur + i)) | unknown8(load(up + i)) | unknown8(load(down + i));
      std::memcpy(flags + (i - lo), &u, sizeof u);
    }
    for (; i < hi; ++i) flags[i - lo] = static_cast<std::uint8_t>(unknown1(cur[i]) | unknown1(up[i]) | unknown1(down[i]));
    // Replicate at the grid's left and right edges (adds no unknown).
    flags[-1] = flags[0];
    flags[hi - lo] = flags[hi - lo - 1];
    std::uint8_t* out = mask + std::size_t(j) * std::size_t(width);
    // Frontier: open (exactly bit 0 of the class) with a flagged column among the three.
    i = w.i_begin;
    for (; i + 8 <= w.i_end; i += 8) {
      const int t = i - lo;
      const std::uint64_t around = load(flags + t - 1) | load(flags + t) | load(flags + t + 1);
      const std::uint64_t f = load(cur + i) & kOnes & around;
      std::memcpy(out + i, &f, sizeof f);
    }
    for (; i < w.i_end; ++i) {
      const int t = i - lo;
      const std::uint8_t around = static_cast<std::uint8_t>(flags[t - 1] | flags[t] | flags[t + 1]);
      out[i] = static_cast<std::uint8_t>((cur[i] == std::uint8_t(CellClass::kOpen)) & around);
    }
  }
}

/// Appends, in row-major order, the index of every cell of `window`
/// (clipped) whose mask byte is non-zero; skips zero runs eight bytes at a
/// time, since frontier cells are a thin border in a large map.
inline void append_marked_cells(const std::uint8_t* mask, int width, int height, const CellWindow& window,
                                std::vector<std::uint32_t>& out) {
  const CellWindow w = window.clipped(width, height);
  if (w.empty()) return;
  for (int j = w.j_begin; j < w.j_end; ++j) {
    const std::size_t row = std::size_t(j) * std::size_t(width);
    int i = w.i_begin;
    while (i < w.i_end) {
      if (i + 8 <= w.i_end) {
        std::uint64_t word;
        std::memcpy(&word, mask + row + std::size_t(i), sizeof word);
        if (word == 0) {
          i += 8;
          continue;
        }
      }
      if (mask[row + std::size_t(i)] != 0) out.push_back(static_cast<std::uint32_t>(row + std::size_t(i)));
      ++i;
    }
  }
}

/// Reference rule for one cell, straight from the definition (tests and
/// the naive baseline use it): open, and some in-grid 8-neighbour unknown.
[[nodiscard]] inline bool is_frontier_cell(const ClassifiedGrid& grid, int i, int j) noexcept {
  if (grid.at(i, j) != CellClass::kOpen) return false;
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if ((di != 0 || dj != 0) && grid.contains(i + di, j + dj) && grid.at(i + di, j + dj) == CellClass::kUnknown) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace travkit::exploration
