// Opportunistic scheduling (concepts §6): the exact workstation search
// against a plain breadth-first search over every action, hand-checked
// figures, the online policy, and the parsers' errors.
#include <tuple>
#include <algorithm>
#include <deque>
#include <map>
#include <numeric>
#include <set>

#include <gtest/gtest.h>

#include "core/scheduling/ArmAssignment.hpp"
#include "core/scheduling/ArrivalOrders.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/support/InputError.hpp"
#include "core/scheduling/MateCompletion.hpp"
#include "core/scheduling/OnlinePolicy.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/model/Synthetic.hpp"
#include "core/scheduling/Workstation.hpp"
#include "tests/support/BruteSchedule.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using test::BruteRule;
using test::BruteState;
using test::Mask;
using test::bruteAllows;
using test::bruteFixed;
using test::bruteLeast;
using test::brutePrecedence;
using test::maskOf;

// Replays a schedule with the semantics of concepts §6; returns its length or
// -1 when an action is not allowed.
int replay(const AndOrGraph& g, const BruteRule& r, int arms, const std::vector<int>& order,
           const std::vector<WorkstationAction>& trace) {
  BruteState s;
  auto take = [](std::vector<Mask>& from, Mask x) {
    auto it = std::find(from.begin(), from.end(), x);
    if (it == from.end()) return false;
    from.erase(it);
    return true;
  };
  for (const auto& a : trace) {
    const Mask item = a.kind == WorkstationAction::Mate ? 0 : maskOf(g.nodeParts(a.item));
    switch (a.kind) {
      case WorkstationAction::Acquire:
        if (s.next >= static_cast<int>(order.size()) || item != (Mask{1} << order[s.next]) ||
            static_cast<int>(s.held.size()) >= arms)
          return -1;
        s.held.push_back(item);
        ++s.next;
        break;
      case WorkstationAction::Buffer:
        if (!take(s.held, item)) return -1;
        s.buffered.push_back(item);
        break;
      case WorkstationAction::Retrieve:
        if (static_cast<int>(s.held.size()) >= arms || !take(s.buffered, item)) return -1;
        s.held.push_back(item);
        break;
      case WorkstationAction::Mate: {
        std::vector<Mask> kids;
        for (std::uint32_t c : g.arcChildren(a.item)) kids.push_back(maskOf(g.nodeParts(c)));
        if (!bruteAllows(g, r, s, kids)) return -1;
        Mask joined = 0;
        for (Mask k : kids) {
          if (!take(s.held, k)) return -1;
          joined |= k;
        }
        s.held.push_back(joined);
        ++s.mates;
        break;
      }
    }
  }
  const Mask all = (Mask{1} << g.partCount()) - 1;
  if (s.next != g.partCount() || s.held.size() + s.buffered.size() != 1) return -1;
  if ((s.held.empty() ? s.buffered[0] : s.held[0]) != all) return -1;
  return static_cast<int>(trace.size());
}

struct Rules {
  FixedSequence sequence;
  PrecedenceDiagram diagram;
  FixedSequenceRule fixed;
  PrecedenceRule precedence;
  AndOrRule andor;
  Rules(const AndOrGraph& g, const Product& p, const Plan& plan)
      : sequence(sequenceOfPlan(plan)),
        diagram(diagramOfTree(g, p, plan)),
        fixed(sequence),
        precedence(g, p, diagram) {}
};

// Every order, every representation: the exact search equals the brute
// force, its schedule replays to that figure, and the online policy is
// never better.
void crossCheck(const AndOrGraph& g, const Product& p, int arms, const std::string& label) {
  const PlanResult best = bestAssemblyPlans(g, p, {});
  ASSERT_EQ(best.status, PlanStatus::Solved) << label;
  Rules rules(g, p, best.plans[0]);
  const JoinIndex joins(g);
  const std::vector<std::pair<const MateRule*, BruteRule>> cases{
      {&rules.fixed, bruteFixed(g, rules.sequence)},
      {&rules.precedence, brutePrecedence(p, rules.diagram)},
      {&rules.andor, BruteRule{}}};
  for (const auto& [rule, brute] : cases) {
    Workstation ws(joins, *rule, arms, 1000000);
    MateCompletion completion(joins, *rule, arms, 1000000);
    for (const auto& order : allOrders(p.partCount())) {
      std::vector<WorkstationAction> trace, onlineTrace;
      const auto exact = ws.leastActions(order, &trace);
      const auto expected = bruteLeast(g, brute, arms, order);
      ASSERT_EQ(exact, expected) << label << " " << rule->name();
      const auto online = onlineActions(joins, *rule, completion, arms, order, &onlineTrace);
      if (!exact) {
        EXPECT_FALSE(online) << label;
        continue;
      }
      EXPECT_EQ(replay(g, brute, arms, order, trace), *exact) << label << " " << rule->name();
      ASSERT_TRUE(online) << label << " " << rule->name();
      EXPECT_GE(*online, *exact) << label;
      EXPECT_EQ(replay(g, brute, arms, order, onlineTrace), *online) << label << " " << rule->name();
    }
  }
}

TEST(Schedule, ExactSearchMatchesBreadthFirstOnSmallProducts) {
  crossCheck(test::simpleGraph(), test::simpleAnalysis().product(), 2, "simple");
  for (const std::string spec : {"chain:5", "star:5", "complete:4", "random:5:2.2:3", "random:6:2.4:11"}) {
    ProductAnalysis a(syntheticProduct(spec));
    crossCheck(a.buildGraph().graph, a.product(), 2, spec);
  }
}

TEST(Schedule, ThreeManipulatorsAndTernaryMates) {
  for (const std::string spec : {"chain:5", "complete:4", "random:5:2.4:5"}) {
    ProductAnalysis a(syntheticProduct(spec));
    BuildOptions o;
    o.maxArity = 3;
    const auto built = a.buildGraph(o);
    crossCheck(built.graph, a.product(), 3, spec + " arms 3");
  }
}

class SimpleSchedule : public ::testing::Test {
 protected:
  const AndOrGraph& g = test::simpleGraph();
  const Product& p = test::simpleAnalysis().product();
  JoinIndex joins{g};

  std::vector<int> order(const std::string& text) { return arrivalOrders(p, text, "test")[0]; }
  int least(const MateRule& rule, const std::string& text, int arms = 2) {
    Workstation ws(joins, rule, arms, 100000);
    return ws.leastActions(order(text)).value_or(-1);
  }
};

TEST_F(SimpleSchedule, FixedSequenceByHand) {
  const FixedSequenceRule rule(
      parseFixedSequence(p, joins, "cap|receptacle; cap+receptacle|stick; cap+receptacle+stick|handle", "--fixed"));
  // In sequence order: acquire, acquire, mate, then acquire and mate twice.
  EXPECT_EQ(least(rule, "cap,receptacle,stick,handle"), 7);
  // The stick comes too early: buffered and retrieved once.
  EXPECT_EQ(least(rule, "stick,cap,receptacle,handle"), 9);
  // Handle and stick both wait while cap and receptacle are joined.
  EXPECT_EQ(least(rule, "handle,stick,receptacle,cap"), 11);
}

TEST_F(SimpleSchedule, PrecedenceAndAndOrByHand) {
  // No order among the three screwed or inserted liaisons: stick|handle
  // (which establishes only stick-handle) is never an operation of its own.
  const PrecedenceRule free(g, p, parsePrecedenceDiagram(p, "cap-receptacle; receptacle-handle; stick-receptacle", "--precedence"));
  EXPECT_EQ(least(free, "handle,stick,receptacle,cap"), 9);
  EXPECT_EQ(least(AndOrRule{}, "handle,stick,receptacle,cap"), 7);
  // A strict order that matches the fixed sequence above.
  const PrecedenceRule chain(g, p,
                             parsePrecedenceDiagram(p, "cap-receptacle < stick-receptacle < receptacle-handle", "x"));
  EXPECT_EQ(least(chain, "handle,stick,receptacle,cap"), 11);
  EXPECT_EQ(least(chain, "cap,receptacle,stick,handle"), 7);
}

TEST(Schedule, ClosedForms) {
  // Every pair joins in complete:N, so no order needs the buffer: 2N - 1.
  // A fixed sequence that adds p2, p3, ... to p1 in turn, with the parts
  // arriving in reverse: all but p1 and p2 wait in the buffer: 4N - 5.
  for (int n : {3, 5, 7}) {
    ProductAnalysis a(syntheticProduct("complete:" + std::to_string(n)));
    const auto built = a.buildGraph();
    const JoinIndex joins(built.graph);
    const AndOrRule andor;
    Workstation ws(joins, andor, 2, 1000000);
    for (const auto& o : sampledOrders(n, 20, 5)) EXPECT_EQ(ws.leastActions(o), 2 * n - 1);

    ProductAnalysis c(syntheticProduct("chain:" + std::to_string(n)));
    const auto chain = c.buildGraph();
    const JoinIndex cj(chain.graph);
    std::string text, sofar = "p1";
    for (int i = 2; i <= n; ++i) {
      text += (text.empty() ? "" : "; ") + sofar + "|p" + std::to_string(i);
      sofar += "+p" + std::to_string(i);
    }
    const FixedSequenceRule fixed(parseFixedSequence(c.product(), cj, text, "--fixed"));
    Workstation fw(cj, fixed, 2, 1000000);
    std::vector<int> reverse(static_cast<std::size_t>(n));
    std::iota(reverse.rbegin(), reverse.rend(), 0);
    EXPECT_EQ(fw.leastActions(reverse), 4 * n - 5) << n;
    std::vector<int> forward(static_cast<std::size_t>(n));
    std::iota(forward.begin(), forward.end(), 0);
    EXPECT_EQ(fw.leastActions(forward), 2 * n - 1) << n;
  }
}

TEST_F(SimpleSchedule, ObstaclesAreFoundFromTheSingleParts) {
  // Only cap-receptacle is an operation: nothing else can ever be joined.
  const PrecedenceRule rule(g, p, parsePrecedenceDiagram(p, "cap-receptacle", "--precedence"));
  MateCompletion c(joins, rule, 2, 10000);
  std::vector<std::uint32_t> singles;
  for (int i = 0; i < 4; ++i) singles.push_back(static_cast<std::uint32_t>(g.findNode(PartSet::single(i))));
  EXPECT_FALSE(c.completable(singles, 0));
  std::set<std::string> dead;
  for (std::uint32_t b : c.deadEnd()) dead.insert(p.partSetName(g.nodeParts(b)));
  EXPECT_EQ(dead, (std::set<std::string>{"cap+receptacle", "stick", "handle"}));
  Workstation ws(joins, rule, 2, 10000);
  EXPECT_FALSE(ws.leastActions(order("cap,stick,receptacle,handle")));
}

TEST_F(SimpleSchedule, OnlinePolicyFollowsItsRule) {
  const FixedSequenceRule rule(
      parseFixedSequence(p, joins, "cap|receptacle; cap+receptacle|stick; cap+receptacle+stick|handle", "--fixed"));
  MateCompletion c(joins, rule, 2, 10000);
  std::vector<WorkstationAction> trace;
  // When the receptacle arrives, handle and stick are held and neither is in
  // the next mate (cap|receptacle): the one later in product order, handle,
  // is put down. When the cap arrives, the stick is put down, not the
  // receptacle that the next mate needs.
  EXPECT_EQ(onlineActions(joins, rule, c, 2, order("cap,receptacle,stick,handle"), &trace), 7);
  EXPECT_EQ(onlineActions(joins, rule, c, 2, order("handle,stick,receptacle,cap"), &trace), 11);
  std::vector<std::string> text;
  for (const auto& a : trace) text.push_back(actionText(g, a));
  EXPECT_EQ(text, (std::vector<std::string>{"acquire handle", "acquire stick", "buffer handle", "acquire receptacle",
                                            "buffer stick", "acquire cap", "mate cap|receptacle", "retrieve stick",
                                            "mate cap+receptacle|stick", "retrieve handle",
                                            "mate cap+stick+receptacle|handle"}));
}

TEST_F(SimpleSchedule, SequenceErrors) {
  auto message = [&](const std::string& text) {
    try {
      parseFixedSequence(p, joins, text, "--fixed");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("cap|stick; cap+stick|handle; cap+stick+handle|receptacle").find("mate 2"), std::string::npos);
  EXPECT_NE(message("cap|stick; cap+stick|handle; cap+stick+handle|receptacle").find("not a hyperarc"),
            std::string::npos);
  EXPECT_NE(message("cap|receptacle; cap+stick|handle").find("not a subassembly at this point"), std::string::npos);
  EXPECT_NE(message("cap|receptacle; cap+receptacle|stick").find("must assemble the whole product"),
            std::string::npos);
  EXPECT_NE(message("cap|bolt").find("unknown part \"bolt\""), std::string::npos);
  EXPECT_NE(message("cap").find("A|B"), std::string::npos);
  EXPECT_NE(message("cap|receptacle;; cap+receptacle|stick").find("empty mate"), std::string::npos);
  EXPECT_EQ(message("cap|receptacle; cap+receptacle|stick; cap+stick+receptacle|handle;"), "accepted");
}

TEST_F(SimpleSchedule, DiagramErrors) {
  auto message = [&](const std::string& text) {
    try {
      parsePrecedenceDiagram(p, text, "--precedence");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("cap-handle < cap-receptacle").find("no liaison between these parts"), std::string::npos);
  EXPECT_NE(message("cap-bolt").find("unknown liaison \"cap-bolt\""), std::string::npos);
  EXPECT_NE(message("cap-receptacle < stick-receptacle; stick-receptacle < receptacle-handle < cap-receptacle")
                .find("cycle: cap-receptacle < stick-receptacle < receptacle-handle < cap-receptacle"),
            std::string::npos);
  EXPECT_NE(message("cap-receptacle < receptacle-cap").find("cannot precede itself"), std::string::npos);
  EXPECT_NE(message("cap-receptacle < ").find("empty liaison"), std::string::npos);
  EXPECT_EQ(message("receptacle-cap < stick-receptacle"), "accepted");
}

TEST(Schedule, DefaultDiagramAndSequenceText) {
  const AndOrGraph& g = test::simpleGraph();
  const Product& p = test::simpleAnalysis().product();
  const PlanResult best = bestAssemblyPlans(g, p, {});
  const auto d = diagramOfTree(g, p, best.plans[0]);
  // Round trips through the text forms.
  const auto again = parsePrecedenceDiagram(p, precedenceDiagramText(p, d), "x");
  EXPECT_EQ(again.liaisons.size(), d.liaisons.size());
  EXPECT_EQ(precedenceDiagramText(p, again), precedenceDiagramText(p, d));
  const JoinIndex joins(g);
  const auto seq = sequenceOfPlan(best.plans[0]);
  EXPECT_EQ(parseFixedSequence(p, joins, fixedSequenceText(g, seq), "x").hyperarcs, seq.hyperarcs);
  // The tree's own sequence is allowed by its diagram.
  const PrecedenceRule rule(g, p, d);
  Workstation ws(joins, rule, 2, 10000);
  const FixedSequenceRule fixed(seq);
  Workstation wf(joins, fixed, 2, 10000);
  for (const auto& o : allOrders(4)) EXPECT_LE(*ws.leastActions(o), *wf.leastActions(o));
}

TEST(Schedule, ArrivalOrders) {
  const Product& p = test::simpleAnalysis().product();
  EXPECT_EQ(arrivalOrders(p, "all", "--orders").size(), 24u);
  const auto a = arrivalOrders(p, "sample:5:7", "--orders");
  EXPECT_EQ(a, arrivalOrders(p, "sample:5:7", "--orders"));
  EXPECT_EQ(std::set<ArrivalOrder>(a.begin(), a.end()).size(), 5u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_NE(a, arrivalOrders(p, "sample:5:8", "--orders"));
  EXPECT_EQ(arrivalOrders(p, "sample:100:1", "--orders").size(), 24u);  // K >= N!: every order
  EXPECT_EQ(arrivalOrders(p, "handle, cap,stick,receptacle; cap,stick,receptacle,handle", "--orders"),
            (std::vector<ArrivalOrder>{{3, 0, 1, 2}, {0, 1, 2, 3}}));
  for (const std::string bad : {"cap,stick", "cap,cap,stick,handle", "cap,stick,receptacle,bolt", "sample:0:1",
                                "sample:x:1", "sample:5", ""})
    EXPECT_THROW(arrivalOrders(p, bad, "--orders"), InputError) << bad;
  const Product big = syntheticProduct("chain:10");
  try {
    arrivalOrders(big, "all", "--orders");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("use sample:K:SEED"), std::string::npos);
  }
}

TEST(Schedule, LimitIsReported) {
  ProductAnalysis a(syntheticProduct("complete:7"));
  const auto built = a.buildGraph();
  const JoinIndex joins(built.graph);
  const AndOrRule rule;
  Workstation ws(joins, rule, 2, 1000);
  EXPECT_THROW(ws.leastActions(allOrders(7)[0]), WorkstationLimit);
}

// Every schedule the search returns can be given to the arms: an acquire or
// a retrieve always finds a free arm, a mate finds each child in an arm, and
// at the end one arm holds the whole product.
TEST(ArmAssignment, EverySearchedScheduleFitsTheArms) {
  for (const auto& [spec, arms, arity] : std::vector<std::tuple<std::string, int, int>>{
           {"simple", 2, 2}, {"chain:5", 2, 2}, {"random:6:2.4:11", 2, 2}, {"complete:4", 3, 3}}) {
    std::optional<ProductAnalysis> own;
    const Product* p = &test::simpleAnalysis().product();
    AndOrGraph built;
    const AndOrGraph* g = &test::simpleGraph();
    if (spec != "simple") {
      own.emplace(syntheticProduct(spec));
      BuildOptions o;
      o.maxArity = arity;
      built = own->buildGraph(o).graph;
      g = &built;
      p = &own->product();
    }
    const JoinIndex joins(*g);
    const AndOrRule rule;
    Workstation ws(joins, rule, arms, 1000000);
    for (const auto& order : arrivalOrders(*p, "sample:40:3", "test")) {
      std::vector<WorkstationAction> trace;
      ASSERT_TRUE(ws.leastActions(order, &trace)) << spec;
      const auto lanes = assignArms(*g, trace, arms);
      ASSERT_EQ(lanes.size(), trace.size());
      std::vector<int> busy(static_cast<std::size_t>(arms), 0);
      for (std::size_t k = 0; k < trace.size(); ++k) {
        const auto& use = lanes[k];
        ASSERT_FALSE(use.empty());
        for (int a : use) ASSERT_TRUE(a >= 0 && a < arms) << spec;
        if (trace[k].kind == WorkstationAction::Mate) {
          EXPECT_EQ(use.size(), g->arcChildren(trace[k].item).size()) << spec;
          EXPECT_TRUE(std::is_sorted(use.begin(), use.end()));
          for (std::size_t j = 1; j < use.size(); ++j) busy[static_cast<std::size_t>(use[j])] = 0;
        } else {
          EXPECT_EQ(use.size(), 1u);
          busy[static_cast<std::size_t>(use[0])] = trace[k].kind == WorkstationAction::Buffer ? 0 : 1;
        }
      }
      EXPECT_EQ(std::count(busy.begin(), busy.end(), 1), 1) << spec << ": one arm holds the product at the end";
    }
  }
}

TEST(ArmAssignment, RejectsATraceTheArmsCannotDo) {
  const AndOrGraph& g = test::simpleGraph();
  // Three acquires in a row with two arms.
  std::vector<WorkstationAction> trace;
  for (std::uint32_t n = 0; n < g.nodeCount() && trace.size() < 3; ++n)
    if (g.nodeSize(n) == 1) trace.push_back({WorkstationAction::Acquire, n});
  EXPECT_THROW(assignArms(g, trace, 2), std::invalid_argument);
  EXPECT_EQ(assignArms(g, std::span(trace).first(2), 2), (std::vector<std::vector<int>>{{0}, {1}}));
  // A mate whose children nobody holds.
  const std::vector<WorkstationAction> mate{{WorkstationAction::Mate, 0}};
  EXPECT_THROW(assignArms(g, mate, 2), std::invalid_argument);
}

}  // namespace
}  // namespace asmplan
