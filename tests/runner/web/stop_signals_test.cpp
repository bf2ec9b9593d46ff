// Serving until a stop signal: SIGTERM or SIGINT reaches the watcher (not the process's
// default action), calls stop once, and the mask is as it was afterwards.
#include "runner/web/stop_signals.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

namespace facestudy::web {
namespace {

bool Blocked(int sig) {
  sigset_t now;
  pthread_sigmask(SIG_BLOCK, nullptr, &now);
  return sigismember(&now, sig) == 1;
}

// A stand-in server under `signals`: runs until stopped, sending itself `sig` once it
// runs; counts the calls of stop in `stops`.
int ServeAndSignal(StopSignals& signals, int sig, int* stops) {
  std::atomic<bool> stopped = false;
  EXPECT_TRUE(Blocked(SIGINT) && Blocked(SIGTERM));
  return signals.Run(
      [&] {
        ::kill(::getpid(), sig);  // to the process: only the watcher takes it
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!stopped && std::chrono::steady_clock::now() < give_up)
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
      },
      [&] {
        ++*stops;
        stopped = true;
      });
}

TEST(StopSignals, SigtermAndSigintStopTheRunOnceAndTheMaskIsRestored) {
  ASSERT_FALSE(Blocked(SIGTERM));
  for (const int sig : {SIGTERM, SIGINT}) {
    int stops = 0;
    {
      StopSignals signals;
      EXPECT_EQ(ServeAndSignal(signals, sig, &stops), sig);
    }
    EXPECT_EQ(stops, 1);
    EXPECT_FALSE(Blocked(SIGINT));
    EXPECT_FALSE(Blocked(SIGTERM));
  }
}

TEST(StopSignals, ARunThatEndsByItselfReturnsZeroWithoutStop) {
  int stops = 0;
  {
    StopSignals signals;
    EXPECT_EQ(signals.Run([] {}, [&] { ++stops; }), 0);
  }
  EXPECT_EQ(stops, 0);
  EXPECT_FALSE(Blocked(SIGTERM));
}

TEST(StopSignals, AnExceptionOfTheRunEndsTheWatcherAndPropagates) {
  int stops = 0;
  StopSignals signals;
  EXPECT_THROW(signals.Run([] { throw std::runtime_error("bind failed"); }, [&] { ++stops; }),
               std::runtime_error);
  EXPECT_EQ(stops, 0);
}

TEST(StopSignals, ASecondSignalWhileStoppingIsTakenNotFatal) {
  int stops = 0;
  {
    StopSignals signals;
    EXPECT_EQ(ServeAndSignal(signals, SIGINT, &stops), SIGINT);
    ::kill(::getpid(), SIGINT);  // pending, blocked: taken by the destructor
  }
  EXPECT_EQ(stops, 1);  // and this process still runs: the second Ctrl-C did not kill it
}

}  // namespace
}  // namespace facestudy::web
