// The portfolio (flax/portfolio.hpp), the stop token it cancels through (flax/deadline.hpp), and
// the exhaustive check that refuses small unsolvable subtasks (flax/solve.hpp). No timed
// assertions: "promptly" is checked as "long before the member's own budget".
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <stop_token>
#include <string>
#include <thread>

#include "flax/errors.hpp"
#include "flax/ground_task.hpp"
#include "flax/mazenamo.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/portfolio.hpp"
#include "flax/solve.hpp"
#include "flax/work_meter.hpp"

namespace flax {
namespace {

LiftedTask maze(const std::string& text) {
  return mazenamo::task_from_map(mazenamo::parse_map_text(text, "<test>"));
}

LiftedTask reference_task(const std::string& suite, int index) {
  const std::string reference = FLAX_TEST_DATA_DIR "/reference/";
  return load_task(reference + "domains/mazenamo.pddl", reference + "mazenamo/" + suite +
                                                            "/mazenamo_problem_" +
                                                            std::to_string(index) + ".pddl");
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(Deadline, AStopRequestExpiresItAndItsCopies) {
  std::stop_source stop;
  const Deadline deadline = Deadline::never().with_stop(stop.get_token());
  const Deadline slice = deadline.sooner(3600);
  const Deadline later = deadline.at(Deadline::Clock::now() + std::chrono::hours(1));
  EXPECT_FALSE(deadline.expired());
  EXPECT_FALSE(slice.expired());
  stop.request_stop();
  EXPECT_TRUE(deadline.expired());
  EXPECT_TRUE(slice.expired());
  EXPECT_TRUE(later.expired());
  EXPECT_EQ(deadline.remaining_seconds(), 0.0);
  EXPECT_FALSE(Deadline::never().expired());
}

TEST(Portfolio, MembersAreDistinctAndStartWithTheChosenMethod) {
  MethodOptions flax_options;
  flax_options.method = Method::kFlax;
  std::vector<PortfolioMember> two = portfolio_members(flax_options, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].name, std::string("flax/") + kDefaultEngine);
  EXPECT_EQ(two[1].name, std::string("pure/") + kDefaultEngine);
  EXPECT_EQ(portfolio_members(flax_options, 1).size(), 1u);
  EXPECT_EQ(portfolio_members(flax_options, 64).size(), 4u);
  // In a portfolio the exhaustive check keeps only its node caps (no wall-clock share, which
  // would make a member's work count vary between runs); alone it keeps its shares.
  for (const PortfolioMember& member : two) {
    EXPECT_EQ(member.options.exhaustive_check.share, 1.0) << member.name;
    EXPECT_EQ(member.options.exhaustive_check.projection_share, 1.0) << member.name;
  }
  EXPECT_EQ(portfolio_members(flax_options, 1)[0].options.exhaustive_check.share,
            flax_options.exhaustive_check.share);
  MethodOptions pure;
  pure.method = Method::kPure;
  std::vector<PortfolioMember> pures = portfolio_members(pure, 8);
  ASSERT_EQ(pures.size(), 2u);
  EXPECT_EQ(pures[1].name, "pure/gbfs-ff");
  // An optimal engine keeps its optimality: no satisficing member.
  pure.engine = "astar-lmcut";
  EXPECT_EQ(portfolio_members(pure, 8).size(), 1u);
}

// Member 0 (blind A* on a 10x10 hard task: minutes) would need far longer than its budget;
// member 1 (lama-first: about a second) solves the task. Member 1 must win with a plan valid on
// the full task, and member 0 must be stopped long before its own budget ends.
TEST(Portfolio, FirstValidPlanWinsAndTheOthersStop) {
  const LiftedTask task = reference_task("10x10_hard", 0);
  MethodOptions slow;
  slow.method = Method::kPure;
  slow.engine = "astar-blind";
  slow.time_limit = 300;
  MethodOptions fast = slow;
  fast.engine = "lama-first";
  const auto start = std::chrono::steady_clock::now();
  PortfolioResult result = run_portfolio(task, {{"slow", slow}, {"fast", fast}});
  const double took = seconds_since(start);
  ASSERT_TRUE(result.winner.has_value());
  EXPECT_EQ(*result.winner, 1u);
  ASSERT_TRUE(result.result.plan.has_value());
  EXPECT_TRUE(validate(task, *result.result.plan).valid);
  EXPECT_EQ(result.result.status, SearchStatus::kSolved);
  ASSERT_EQ(result.members.size(), 2u);
  EXPECT_TRUE(result.members[0].stopped);
  EXPECT_FALSE(result.members[0].result.plan.has_value());
  EXPECT_EQ(result.members[0].result.status, SearchStatus::kTimeLimit);
  // Generous for a loaded machine and sanitizer builds: the budget is 300 s.
  EXPECT_LT(took, 100.0);
}

TEST(Portfolio, OneMemberIsTheMethodItself) {
  const LiftedTask task = reference_task("10x10_easy", 1);
  MethodOptions pure;
  pure.method = Method::kPure;
  pure.time_limit = 60;
  const MethodResult alone = run_method(task, pure);
  PortfolioResult result = run_portfolio(task, portfolio_members(pure, 1));
  ASSERT_TRUE(alone.plan && result.result.plan);
  EXPECT_EQ(*alone.plan, *result.result.plan);
  EXPECT_EQ(result.winner, std::optional<size_t>(0));
}

// A member that fails (here: an unknown engine) stops the others, and its error is the call's.
TEST(Portfolio, AMemberErrorStopsTheOthersAndIsRethrown) {
  const LiftedTask task = reference_task("10x10_expert", 0);
  MethodOptions slow;
  slow.method = Method::kPure;
  slow.engine = "astar-blind";
  slow.time_limit = 300;
  MethodOptions broken = slow;
  broken.engine = "no-such-engine";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(run_portfolio(task, {{"slow", slow}, {"broken", broken}}), FlaxError);
  EXPECT_LT(seconds_since(start), 100.0);
}

// A member's prepare hook runs on its own thread: member 0's hook waits, counting no work, until
// some member has answered (the shared bound its meter compares with is set), then counts work,
// 1,000 units a step, until its stop comes. Member 1 runs meanwhile and wins. Were the hooks run
// before the members start, nobody would answer while member 0 waits, and the test would fail on
// its wait's cap. Waiting for the answer (rather than counting at some rate from the start) keeps
// the test free of timing: however slow member 1 is (sanitizers, a loaded machine), member 0 is
// still behind when it answers.
TEST(Portfolio, APrepareHookDelaysOnlyItsOwnMember) {
  const LiftedTask task = reference_task("10x10_easy", 1);
  MethodOptions pure;
  pure.method = Method::kPure;
  pure.time_limit = 300;
  bool saw_answer = false;
  bool saw_stop = false;
  PortfolioMember waiting{"waiting", pure};
  waiting.prepare = [&saw_answer, &saw_stop](MethodOptions& options) {
    const WorkMeter* meter = detail::current_work_meter;
    if (meter == nullptr || meter->bound == nullptr) return;
    const auto start = std::chrono::steady_clock::now();
    while (meter->bound->load() == std::numeric_limits<uint64_t>::max() &&
           seconds_since(start) < 100.0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    saw_answer = meter->bound->load() != std::numeric_limits<uint64_t>::max();
    while (!options.stop.stop_requested() && seconds_since(start) < 100.0) {
      count_work(1000);
    }
    saw_stop = options.stop.stop_requested();
  };
  MethodOptions lama = pure;
  lama.engine = "lama-first";
  const PortfolioResult result = run_portfolio(task, {waiting, {"fast", lama}});
  EXPECT_TRUE(saw_answer);
  EXPECT_TRUE(saw_stop);
  ASSERT_EQ(result.winner, std::optional<size_t>(1));
  ASSERT_TRUE(result.result.plan.has_value());
  EXPECT_TRUE(validate(task, *result.result.plan).valid);
  EXPECT_TRUE(result.members[0].stopped);
  // Behind the winner's count when it answered, member 0 ran on until its own count passed it
  // (then stopped at once: within one step of 1,000 units and what its stopped call counts), so it
  // returned after the winner.
  EXPECT_GT(result.members[0].work, result.members[1].work);
  EXPECT_LT(result.members[0].work, result.members[1].work + 5000);
  EXPECT_GT(result.members[0].finished_at, result.members[1].finished_at);
}

// The virtual clock makes the winner independent of timing. Two pure members (lama-first and
// gbfs-ff) both solve a 10x10 task within milliseconds of each other. Run as they are, then with
// the winner held back 300 ms before it starts (its prepare hook sleeps, counting no work), then
// with the loser held back: the winner, its plan and its work count are the same every time. In
// the run where the winner is held back, the loser returns its own plan first in wall time, so the
// first-finisher rule would have picked it.
TEST(Portfolio, TheWinnerDoesNotDependOnTiming) {
  const LiftedTask task = reference_task("10x10_easy", 1);
  MethodOptions lama;
  lama.method = Method::kPure;
  lama.engine = "lama-first";
  lama.time_limit = 300;
  MethodOptions gbfs = lama;
  gbfs.engine = "gbfs-ff";
  auto delayed = [](PortfolioMember member, int milliseconds) {
    member.prepare = [milliseconds](MethodOptions&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds));
    };
    return member;
  };
  const PortfolioMember a{"lama", lama}, b{"gbfs", gbfs};
  const PortfolioResult plain = run_portfolio(task, {a, b});
  ASSERT_TRUE(plain.winner.has_value());
  ASSERT_TRUE(plain.result.plan.has_value());
  const size_t winner = *plain.winner, loser = 1 - winner;
  for (int run = 0; run < 2; ++run) {
    for (size_t held : {winner, loser}) {
      const PortfolioResult again = run_portfolio(
          task, {held == 0 ? delayed(a, 300) : a, held == 1 ? delayed(b, 300) : b});
      ASSERT_EQ(again.winner, plain.winner) << "held back: member " << held;
      ASSERT_TRUE(again.result.plan.has_value());
      EXPECT_EQ(*again.result.plan, *plain.result.plan);
      EXPECT_EQ(again.members[winner].work, plain.members[winner].work);
      if (held == winner) {
        // The loser was not stopped: it found its plan, before the winner in wall time.
        ASSERT_TRUE(again.members[loser].result.plan.has_value());
        EXPECT_LT(again.members[loser].finished_at, again.members[winner].finished_at);
        EXPECT_GT(again.members[loser].work, again.members[winner].work);
      }
    }
  }
}

// What a hook sets is what its member runs with, and what it throws is the call's error, with one
// member or several.
TEST(Portfolio, APrepareHookSetsItsMembersOptionsAndItsErrorIsTheCalls) {
  const LiftedTask task = reference_task("10x10_easy", 1);
  MethodOptions pure;
  pure.method = Method::kPure;
  pure.time_limit = 300;
  PortfolioMember limited{"limited", pure};
  limited.prepare = [](MethodOptions& options) { options.node_limit = 1; };
  const PortfolioResult one = run_portfolio(task, {limited});
  EXPECT_FALSE(one.result.plan.has_value());
  EXPECT_EQ(one.result.status, SearchStatus::kNodeLimit);
  PortfolioMember failing{"failing", pure};
  failing.prepare = [](MethodOptions&) {
    throw FlaxError(ExitCode::kBadInput, "model.json: bad model file");
  };
  EXPECT_THROW(run_portfolio(task, {failing}), FlaxError);
  MethodOptions slow = pure;
  slow.engine = "astar-blind";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(run_portfolio(task, {{"slow", slow}, failing}), FlaxError);
  EXPECT_LT(seconds_since(start), 100.0);
}

// The robot must pass a heavy box in a closed corridor: pushing it only moves it towards the
// goal cell. The delete relaxation reaches the goal (the cells the box leaves stay empty), so
// grounding cannot refuse the task; its real state space is a handful of states.
constexpr const char* kBoxBeforeTheGoal =
    "#######\n"
    "#>H..G#\n"
    "#######\n"
    "#######\n"
    "#######\n"
    "#######\n"
    "#######\n";

TEST(ExhaustiveCheck, RefusesASmallUnsolvableTaskThatGroundingCannot) {
  const LiftedTask task = maze(kBoxBeforeTheGoal);
  GroundingResult grounded = ground(task);
  ASSERT_EQ(grounded.status, GroundingStatus::kOk) << grounded.reason;
  SearchOptions options;
  options.deadline = Deadline::in_seconds(60);
  const SolveResult result =
      solve(std::move(grounded), task, task, options, ExhaustiveCheck{.nodes = 50000});
  EXPECT_EQ(result.status, SearchStatus::kUnsolvable);
  EXPECT_TRUE(result.decided_by_check);
  EXPECT_NE(result.detail.find("exhaustive check"), std::string::npos) << result.detail;
  EXPECT_LT(result.search.expansions, 1000);
}

// A task with more operators than the check's cap goes straight to the engine (issue 19: the
// check's own set-up cost seconds on million-operator tasks): the same task as above, with the
// cap one below its operator count, is not decided by the check.
TEST(ExhaustiveCheck, SkipsTasksOverItsOperatorCap) {
  const LiftedTask task = maze(kBoxBeforeTheGoal);
  GroundingResult grounded = ground(task);
  ASSERT_EQ(grounded.status, GroundingStatus::kOk) << grounded.reason;
  const int64_t operators = grounded.task.num_operators();
  ASSERT_GT(operators, 1);
  SearchOptions options;
  options.deadline = Deadline::in_seconds(60);
  const SolveResult result =
      solve(std::move(grounded), task, task, options,
            ExhaustiveCheck{.nodes = 50000, .share = 0.1, .max_operators = operators - 1});
  EXPECT_FALSE(result.decided_by_check);
  EXPECT_NE(result.status, SearchStatus::kSolved);
  EXPECT_EQ(result.detail.find("exhaustive check"), std::string::npos) << result.detail;
}

TEST(ExhaustiveCheck, HandsALargeTaskToTheEngine) {
  // 10x10 expert task 0 has far more than 100 reachable states: the check gives up at its cap
  // and the engine decides (here: its node limit).
  const LiftedTask task = reference_task("10x10_expert", 0);
  SearchOptions options;
  options.deadline = Deadline::in_seconds(120);
  options.node_limit = 200;
  const SolveResult result = solve(ground(task), task, task, options, ExhaustiveCheck{.nodes = 100});
  EXPECT_FALSE(result.decided_by_check);
  EXPECT_EQ(result.status, SearchStatus::kNodeLimit);
}

TEST(ExhaustiveCheck, APlanItFindsIsValidOnTheFullTask) {
  const LiftedTask task = maze(
      "#######\n"
      "##v####\n"
      "#.H..G#\n"
      "##.####\n"
      "#######\n"
      "#######\n"
      "#######\n");
  SearchOptions options;
  options.deadline = Deadline::in_seconds(60);
  const SolveResult result =
      solve(ground(task), task, task, options, ExhaustiveCheck{.nodes = 50000});
  ASSERT_EQ(result.status, SearchStatus::kSolved);
  EXPECT_TRUE(result.decided_by_check);
  ASSERT_TRUE(result.plan_on_full.has_value());
  EXPECT_TRUE(validate(task, *result.plan_on_full).valid);
}

}  // namespace
}  // namespace flax
