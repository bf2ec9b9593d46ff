#pragma once
// `facestudy serve` as one call: a protocol served to participants' browsers into a
// study's store until the operator stops it (SIGINT or SIGTERM, StopSignals), with what
// the console says when it listens and when it stops. Trials are committed before their
// reply, so stopping loses nothing.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "runner/web/web_server.h"

namespace facestudy::web {

struct ServeStudyOptions {
  std::filesystem::path protocol;  // the protocol TOML
  std::filesystem::path stimuli;   // the stimulus set; empty: the protocol's own
  std::filesystem::path study;     // the study folder (made when absent)
  ServeOptions server;             // address, port, limits, the server's lines
  // Called once with the protocol, its pairs resolved, before the server checks and loads
  // its movies; what it returns goes to server.info, a line each. The command line makes
  // the catch trials' frozen movies here (catch_movies::MakeCatchMovies). Empty: none.
  std::function<std::vector<std::string>(const protocol::Protocol&)> prepare_movies;
  // The dashboard's token: read from this file (at least 32 characters, its first line),
  // or, when empty, made anew (16 random bytes as hex) and written to <study>/admin_token
  // (mode 0600) for the operator. server.admin_token, when set, is taken as it is.
  std::filesystem::path admin_token_file;
};

struct ServeSummary {
  std::string study_name;                  // the protocol's [study] name
  size_t pairs = 0;                        // the resolved pairs served (trials a block)
  std::string bind;                        // the address listened on, as given
  int port = 0;                            // the bound port (ServeOptions::port 0: the one chosen)
  int trials_recorded = 0;                 // in this run, every one committed
  std::filesystem::path database;          // <study>/study.sqlite
  int stop_signal = 0;                     // SIGINT or SIGTERM; 0: the server ended itself
  std::string admin_token;                 // the dashboard's (for the operator's eyes only)
  std::filesystem::path admin_token_file;  // where it is kept
  // "dashboard: http://<bind>:<port>/admin?token=<token>" (with_token) or, without it,
  // "dashboard: http://<bind>:<port>/admin?token=... (the token is in <file>)".
  std::string DashboardLine(bool with_token) const;
  // "serving <name> (<pairs> trials a block) on http://<bind>:<port>/?participant=ID  (Ctrl-C
  // stops)": a pair, an XAB trial, a rated clip or a MUSHRA item is one trial
  std::string ListeningLine() const;
  // "stopped: <n> trials recorded in this run, all committed to <database>"
  std::string BriefReport() const;
};

// Reads the protocol, refuses one whose timing cannot run in a browser (CheckBrowserTiming),
// resolves its pairs against `stimuli`, calls prepare_movies, makes the study folder ready
// (store::PrepareWritableStudy), opens the server (WebServer: movies, store, port) and
// calls `listening` once with the summary so far (trials_recorded 0); then serves until
// SIGINT or SIGTERM and returns the summary. Throws InputError, before anything listens,
// for a bad protocol, stimulus set, study folder or address.
ServeSummary ServeStudy(const ServeStudyOptions& options,
                        const std::function<void(const ServeSummary&)>& listening);

}  // namespace facestudy::web
