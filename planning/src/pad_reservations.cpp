#include "hangarplan/planning/pad_reservations.h"

#include <algorithm>

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

PadReservations::PadReservations(const std::vector<Hangar>& hangars, double turnaround_s, double buffer_s)
    : turnaround_s_(turnaround_s), buffer_s_(buffer_s) {
  for (const Hangar& h : hangars) pads_.emplace_back(static_cast<std::size_t>(std::max(1, h.pads)));
}

std::vector<PadReservations::Gap> PadReservations::gaps(int hangar, int pad, std::size_t owner) const {
  std::vector<Gap> out;
  double from = -kInf;
  for (const Hold& h : pads_[static_cast<std::size_t>(hangar)][static_cast<std::size_t>(pad)]) {
    if (h.owner == owner) continue;
    if (h.from_s > from) out.push_back({from, h.from_s});
    from = std::max(from, h.until_s);
  }
  if (from < kInf) out.push_back({from, kInf});
  return out;
}

std::optional<PadReservations::Gap> PadReservations::gap_at(int hangar, int pad, double t, std::size_t owner) const {
  for (const Gap& g : gaps(hangar, pad, owner))
    if (g.from_s <= t && t < g.until_s) return g;
  return std::nullopt;
}

bool PadReservations::pad_free(int hangar, int pad, double from_s, std::optional<double> to_s, std::size_t owner) const {
  const double end = to_s ? *to_s + turnaround_s_ : kInf;
  const auto& holds = pads_[static_cast<std::size_t>(hangar)][static_cast<std::size_t>(pad)];
  return std::none_of(holds.begin(), holds.end(), [&](const Hold& h) { return h.owner != owner && h.from_s < end && from_s < h.until_s; });
}

std::optional<int> PadReservations::free_pad(int hangar, double from_s, std::optional<double> to_s, std::size_t owner) const {
  for (int p = 0; p < pads(hangar); ++p)
    if (pad_free(hangar, p, from_s, to_s, owner)) return p;
  return std::nullopt;
}

double PadReservations::free_again_s(int hangar, double from_s, std::optional<double> length_s, std::size_t owner) const {
  double best = kInf;
  for (int p = 0; p < pads(hangar); ++p)
    for (const Gap& g : gaps(hangar, p, owner)) {
      const double start = std::max(g.from_s, from_s);
      const double end = length_s ? start + *length_s + turnaround_s_ : kInf;
      if (end <= g.until_s) {
        best = std::min(best, start);
        break;
      }
    }
  return best;
}

std::vector<std::size_t> PadReservations::holders(int hangar, double from_s, double until_s, std::size_t owner) const {
  std::vector<std::size_t> out;
  for (const auto& holds : pads_[static_cast<std::size_t>(hangar)])
    for (const Hold& h : holds)
      if (h.owner != owner && h.from_s < until_s && from_s < h.until_s && std::find(out.begin(), out.end(), h.owner) == out.end())
        out.push_back(h.owner);
  std::sort(out.begin(), out.end());
  return out;
}

void PadReservations::hold(int hangar, int pad, double from_s, std::optional<double> to_s, std::size_t owner) {
  auto& holds = pads_[static_cast<std::size_t>(hangar)][static_cast<std::size_t>(pad)];
  const Hold h{from_s - buffer_s_, to_s ? *to_s + turnaround_s_ + buffer_s_ : kInf, owner};
  holds.insert(std::upper_bound(holds.begin(), holds.end(), h, [](const Hold& a, const Hold& b) { return a.from_s < b.from_s; }), h);
  held_by_[owner].push_back({hangar, pad});
}

void PadReservations::release(std::size_t owner) {
  const auto it = held_by_.find(owner);
  if (it == held_by_.end()) return;
  for (const auto& [hangar, pad] : it->second) {
    auto& holds = pads_[static_cast<std::size_t>(hangar)][static_cast<std::size_t>(pad)];
    holds.erase(std::remove_if(holds.begin(), holds.end(), [&](const Hold& h) { return h.owner == owner; }), holds.end());
  }
  held_by_.erase(it);
}

void PadReservations::transfer(std::size_t from, std::size_t to) {
  const auto it = held_by_.find(from);
  if (it == held_by_.end()) return;
  for (const auto& [hangar, pad] : it->second)
    for (Hold& h : pads_[static_cast<std::size_t>(hangar)][static_cast<std::size_t>(pad)])
      if (h.owner == from) h.owner = to;
  std::vector<std::pair<int, int>> held = std::move(it->second);
  held_by_.erase(it);
  held_by_[to] = std::move(held);
}

}  // namespace hp
