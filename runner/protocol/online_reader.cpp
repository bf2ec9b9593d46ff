#include "runner/protocol/online_reader.h"

#include <cmath>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace {

using fields::Get;
using fields::Line;

// The line of key `key` of `t`, or the table's own when the key is absent.
int KeyLine(const toml::table& t, const char* key) {
  return t.get(key) ? Line(*t.get(key)) : Line(t);
}

void CheckCompletionUrl(const toml::table& t, const std::string& file, const std::string& url) {
  if (!url.empty() && url.rfind("https://", 0) != 0 && url.rfind("http://", 0) != 0)
    throw InputError(file, KeyLine(t, "completion_url"),
                     "completion_url must start with https:// or http://");
  for (const char c : url)
    if (c <= ' ' || c == '"' || c == '<' || c == '>' || c == '\\' || c == 0x7f)
      throw InputError(file, KeyLine(t, "completion_url"),
                       "completion_url holds a space, quote, angle bracket or control character");
}

// cells, quota_per_cell, abandon_after_minutes.
void ReadCells(const toml::table& t, const std::string& file, OnlineOptions& o) {
  o.cells = Get<int>(t, file, "cells", 0);
  if (o.cells < 0 || o.cells > kMaxCells)
    throw InputError(file, KeyLine(t, "cells"),
                     "cells must be 0 (none) to " + std::to_string(kMaxCells) + ", not " +
                         std::to_string(o.cells));
  o.quota_per_cell = Get<int>(t, file, "quota_per_cell", 0);
  if (t.get("quota_per_cell") && o.cells == 0)
    throw InputError(file, KeyLine(t, "quota_per_cell"),
                     "quota_per_cell needs cells (the counterbalancing cells it fills)");
  if (t.get("quota_per_cell") && o.quota_per_cell < 1)
    throw InputError(file, KeyLine(t, "quota_per_cell"),
                     "quota_per_cell must be at least 1 (participants per cell)");
  o.abandon_after_minutes = Get<double>(t, file, "abandon_after_minutes", 30.0);
  if (!std::isfinite(o.abandon_after_minutes) || o.abandon_after_minutes <= 0)
    throw InputError(file, KeyLine(t, "abandon_after_minutes"),
                     "abandon_after_minutes must be a number of minutes above 0");
}

// consent, screen_out_code, devices, min_width_px, min_height_px, max_repeat_fraction.
void ReadDeviceCheck(const toml::table& t, const std::string& file, OnlineOptions& o) {
  o.consent = Get<std::string>(t, file, "consent", "");
  o.screen_out_code = Get<std::string>(t, file, "screen_out_code", "");
  if (!o.screen_out_code.empty())
    CheckId(o.screen_out_code, "screen-out code", file, KeyLine(t, "screen_out_code"));
  o.devices = Get<std::string>(t, file, "devices", "any");
  if (o.devices != "any" && o.devices != "desktop" && o.devices != "mobile")
    throw InputError(
        file, KeyLine(t, "devices"),
        "devices = \"" + o.devices +
            "\": it must be \"any\", \"desktop\" (no phones or tablets) or \"mobile\"");
  o.min_width_px = Get<int>(t, file, "min_width_px", 0);
  o.min_height_px = Get<int>(t, file, "min_height_px", 0);
  if (o.min_width_px < 0)
    throw InputError(file, KeyLine(t, "min_width_px"), "min_width_px must be 0 (any) or more");
  if (o.min_height_px < 0)
    throw InputError(file, KeyLine(t, "min_height_px"), "min_height_px must be 0 (any) or more");
  o.max_repeat_fraction = Get<double>(t, file, "max_repeat_fraction", 0.1);
  if (!(o.max_repeat_fraction >= 0 && o.max_repeat_fraction <= 1))
    throw InputError(file, KeyLine(t, "max_repeat_fraction"),
                     "max_repeat_fraction must be 0 to 1 (of a participant's trials)");
}

}  // namespace

void ReadOnline(const toml::table& root, const std::string& file, Protocol& p) {
  const toml::table& t = fields::Table(root, file, "online", false);
  fields::OnlyKeys(
      t, file, "[online]",
      {"allow_browser_timing", "store_external_id", "completion_url", "completion_code",
       "repeat_focus_lost", "card_calibration", "virtual_chinrest", "require_signed_links",
       "prolific_study_id", "cells", "quota_per_cell", "abandon_after_minutes", "consent",
       "screen_out_code", "devices", "min_width_px", "min_height_px", "max_repeat_fraction"});
  OnlineOptions& o = p.online;
  o.require_signed_links = Get<bool>(t, file, "require_signed_links", false);
  o.prolific_study_id = Get<std::string>(t, file, "prolific_study_id", "");
  if (!o.prolific_study_id.empty())
    CheckId(o.prolific_study_id, "Prolific study id", file, KeyLine(t, "prolific_study_id"));
  o.allow_browser_timing = Get<bool>(t, file, "allow_browser_timing", false);
  o.store_external_id = Get<bool>(t, file, "store_external_id", false);
  o.completion_url = Get<std::string>(t, file, "completion_url", "");
  o.completion_code = Get<std::string>(t, file, "completion_code", "");
  o.repeat_focus_lost = Get<bool>(t, file, "repeat_focus_lost", false);
  o.card_calibration = Get<bool>(t, file, "card_calibration", false);
  o.virtual_chinrest = Get<bool>(t, file, "virtual_chinrest", false);
  CheckCompletionUrl(t, file, o.completion_url);
  if (!o.completion_code.empty())
    CheckId(o.completion_code, "completion code", file, KeyLine(t, "completion_code"));
  if (o.virtual_chinrest && !o.card_calibration)
    throw InputError(file, KeyLine(t, "virtual_chinrest"),
                     "virtual_chinrest needs card_calibration = true (it measures in mm)");
  ReadCells(t, file, o);
  ReadDeviceCheck(t, file, o);
}

}  // namespace facestudy::protocol
