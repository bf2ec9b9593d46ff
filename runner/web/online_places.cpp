#include "runner/web/online_places.h"

#include <ctime>

namespace facestudy::web {

PlaceState StateOf(const Place& place, WallClock::time_point now, double abandon_after_minutes) {
  if (place.finished) return PlaceState::kFinished;
  if (place.screened_out) return PlaceState::kScreenedOut;
  const std::chrono::duration<double, std::ratio<60>> silent = now - place.last_seen;
  if (silent.count() > abandon_after_minutes) return PlaceState::kAbandoned;
  return place.answered > 0 ? PlaceState::kInProgress : PlaceState::kJoined;
}

const char* StateName(PlaceState state) {
  switch (state) {
    case PlaceState::kJoined:
      return "joined";
    case PlaceState::kInProgress:
      return "in progress";
    case PlaceState::kFinished:
      return "finished";
    case PlaceState::kAbandoned:
      return "abandoned";
    case PlaceState::kScreenedOut:
      return "screened out";
  }
  return "?";
}

bool HoldsPlace(PlaceState state) {
  return state == PlaceState::kJoined || state == PlaceState::kInProgress ||
         state == PlaceState::kFinished;
}

std::vector<CellCount> CountCells(const std::map<std::string, Place>& places,
                                  const protocol::OnlineOptions& o, WallClock::time_point now) {
  std::vector<CellCount> cells(static_cast<size_t>(o.cells));
  for (int c = 0; c < o.cells; ++c) cells[static_cast<size_t>(c)].cell = c + 1;
  for (const auto& [id, place] : places) {
    if (place.cell < 1 || place.cell > o.cells) continue;
    CellCount& count = cells[static_cast<size_t>(place.cell - 1)];
    const PlaceState s = StateOf(place, now, o.abandon_after_minutes);
    if (s == PlaceState::kFinished) ++count.finished;
    if (s == PlaceState::kJoined || s == PlaceState::kInProgress) ++count.in_progress;
    if (s == PlaceState::kAbandoned) ++count.abandoned;
  }
  return cells;
}

int CellToGive(const std::map<std::string, Place>& places, const protocol::OnlineOptions& o,
               WallClock::time_point now) {
  if (o.cells == 0) return 0;
  int best = -1, fewest = 0;
  for (const CellCount& c : CountCells(places, o, now)) {
    if (o.quota_per_cell > 0 && c.held() >= o.quota_per_cell) continue;
    if (best < 0 || c.held() < fewest) best = c.cell, fewest = c.held();
  }
  return best;
}

WallClock::time_point StoreTime(const std::string& text) {
  std::tm tm{};
  if (text.size() != 19 || !strptime(text.c_str(), "%Y-%m-%d %H:%M:%S", &tm)) return {};
  return WallClock::from_time_t(timegm(&tm));
}

}  // namespace facestudy::web
