#pragma once
// The places of an online study: who holds one (joined, in progress, finished), who gave
// theirs up (abandoned: silent for [online] abandon_after_minutes; screened out by the
// device check), and which counterbalancing cell a newcomer gets. Memory only: WebStudy
// keeps one Place per participant, loaded from the store and updated on every request.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"

namespace facestudy::web {

using WallClock = std::chrono::system_clock;

struct Place {
  int cell = 0;  // 0: none
  bool finished = false, screened_out = false;
  bool consented = false, device_passed = false;
  int answered = 0;  // trials answered
  WallClock::time_point last_seen{};
};

enum class PlaceState { kJoined, kInProgress, kFinished, kAbandoned, kScreenedOut };

// finished > screened out > abandoned (not seen for abandon_after_minutes) > in progress
// (a trial answered) > joined.
PlaceState StateOf(const Place& place, WallClock::time_point now, double abandon_after_minutes);
// "joined", "in progress", "finished", "abandoned", "screened out".
const char* StateName(PlaceState state);
// Whether the place counts against its cell's quota: joined, in progress or finished.
bool HoldsPlace(PlaceState state);

struct CellCount {
  int cell = 0;
  int finished = 0, in_progress = 0, abandoned = 0;  // in_progress: joined ones too
  int held() const { return finished + in_progress; }
};

// Cells 1..o.cells with their counts (empty without cells).
std::vector<CellCount> CountCells(const std::map<std::string, Place>& places,
                                  const protocol::OnlineOptions& o, WallClock::time_point now);

// The cell a new participant gets: of the cells below o.quota_per_cell places held (every
// cell without a quota), the one holding fewest, the lowest of equals; 0 without cells; -1
// when every cell is full.
int CellToGive(const std::map<std::string, Place>& places, const protocol::OnlineOptions& o,
               WallClock::time_point now);

// A time the store wrote (SQLite's datetime('now'): UTC "YYYY-MM-DD HH:MM:SS"); the epoch
// for "" or anything else.
WallClock::time_point StoreTime(const std::string& text);

}  // namespace facestudy::web
