// What the viewer shows, as a function of the actions asked of it: the
// plan list, the selected plan playing, a repair, a recovery after an
// execution error, a node clicked, a split explained, a scheduling
// comparison. Scripts and the panels both come here with the same actions
// (app/ViewerScript.hpp); the renderer only draws the content.
#pragma once

#include <string>

#include "app/ViewerScript.hpp"
#include "core/graph/AndOrGraph.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "render/viewer/Viewer.hpp"

namespace asmplan::app {

class ViewerSession {
 public:
  // Throws InputError when the product has no geometry; `file` names the
  // script (or the panels) in error messages. Both must outlive the session.
  // maxStates bounds a scheduling comparison's search (as schedule's --max-states).
  ViewerSession(const ProductAnalysis& analysis, const AndOrGraph& g, std::string file,
                std::size_t maxStates = 5000000);

  // The best plans exist (PlanStatus::Solved), else why not.
  bool hasPlan() const { return kbest_.status == PlanStatus::Solved; }
  const std::string& noPlanReason() const { return kbest_.reason; }

  // A product without a plan: the product at rest, the parts at fault
  // (`fault`) in red, the stuck subassemblies marked on the diagram and
  // `why` in the info panel. Explain, click and break still work; plan,
  // release and schedule say that there is no plan.
  void showNoPlan(const std::string& why, const PartSet& fault);

  // Carries out plan, release, break, click, explain or schedule; returns
  // whether the storyboard changed (the playhead then starts again).
  // Throws InputError(file, "line N", reason) when the action cannot be done.
  bool apply(const ScriptAction& a);

  const render::ViewerContent& content() const { return c_; }

 private:
  std::size_t maxStates_;
  void selectPlan(int n, const std::string& place);
  void listPlans(int selected);

  const ProductAnalysis& analysis_;
  const Product& p_;
  const AndOrGraph& g_;
  std::string file_;
  PlanResult kbest_;  // the five cheapest plans
  std::string noPlan_;  // with no plan: why, as shown
  render::ViewerContent c_;
};

}  // namespace asmplan::app
