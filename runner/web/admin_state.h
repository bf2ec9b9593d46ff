#pragma once
// What the experimenter's dashboard (/admin) shows of a running online study, as JSON:
// every participant's state, progress, catch trials, browser and timing; the cells and
// their quotas; the counts; and the choices made only when the server was started to show
// them (looking at outcomes while collecting is how studies go wrong).

#include <map>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"
#include "runner/store/study_store.h"
#include "runner/web/online_places.h"

namespace facestudy::web {

struct AdminInputs {
  const protocol::Protocol& protocol;
  std::vector<store::OnlineParticipant> participants;  // the store's, in join order
  std::map<std::string, Place> places;                 // WebStudy's, by pseudonym
  WallClock::time_point now;
  bool show_results = false;
  // The study's exclusion rules each participant breaks so far (rule names).
  std::map<std::string, std::vector<std::string>> excluded_by = {};
  std::vector<store::TrialRecord> trials = {};  // with show_results: every answered trial
  std::vector<std::string> notes = {};
};

// {study, now, abandon_after_minutes, show_results, counts{joined, "in progress", finished,
// abandoned, "screened out", excluded}, cells[{cell, quota, finished, in_progress,
// abandoned}], participants[{participant, state, cell, trials_answered, trials_planned,
// catch_right, catch_answered, browser, refresh_hz, dropped_share, last_seen_s, consented,
// device, excluded_by[]}], notes[], results (with show_results only): [{condition_a,
// condition_b, trials, chose_a}] over the trials that are not catch trials}. Every string
// is data: the page shows it as text, never as markup.
std::string AdminStateJson(const AdminInputs& in);

// A browser's short name and major version from its user agent ("Chrome 120", "Firefox
// 121", "Safari 17"), "headless" noted; the first 40 characters of an unknown one.
std::string BrowserName(const std::string& user_agent);

}  // namespace facestudy::web
