// The viewer's Dear ImGui panels, laid out in the current ImGui context:
// the title, the info panel, the step's caption with the cost so far and
// the timeline (or the arm timelines of the schedules shown), and, when
// interactive, the sidebar (plans, repair, execution error, scheduling,
// why). What the user asks for in them comes back as script lines.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/search/PlanCosts.hpp"
#include "render/viewer/Viewer.hpp"
#include "render/viewer/ViewerLayout.hpp"

namespace asmplan::render {

// Where the storyboard is shown and whether it plays; the panels' play
// button, slider and timeline move it.
struct Playhead {
  double now = 0;
  bool playing = false;
};

class ViewerPanels {
 public:
  // The product, the graph, the options and the layout must outlive the panels.
  ViewerPanels(const Product& p, const AndOrGraph& g, const ViewerOptions& o, const ViewerLayout& layout);

  // New content: the steps' weights for the captions, and the sidebar's
  // fields as the content asked for them.
  void show(const ViewerContent& c);
  // Lays out this frame's panels for the content. Requests go to
  // `requests`; true when the user pressed "Reset view".
  bool lay(const ViewerContent& c, Playhead& play, std::vector<std::string>& requests);

  // The shares of the 3D view's height that the panels cover at its top
  // and its bottom (ImGui's context current).
  double topShare(const ViewerContent& c) const;
  double bottomShare(const ViewerContent& c) const;

 private:
  std::vector<std::uint32_t> breakableBlocks(const ViewerContent& c) const;
  float chartsHeight(const ViewerContent& c) const;
  void infoPanel(const ViewerContent& c, float x, float y, float maxW);
  void captionAndTimeline(const ViewerContent& c, Playhead& play, float x0, float x1, float H, float lines2);
  void armTimelines(const ViewerContent& c, float x0, float x1, float H);
  bool sidebar(const ViewerContent& c, Playhead& play, std::vector<std::string>& requests);

  const Product& p_;
  const AndOrGraph& g_;
  const ViewerOptions& o_;
  const ViewerLayout& layout_;
  ArcCosts disassembly_;
  std::vector<long long> weight_;  // per step: its hyperarc's weight (disassembly weights for splits)
  // The sidebar's fields.
  std::string release_;  // the part (or parts) to release
  int breakBlock_ = 0, seed_ = 1;
  long long askedBlock_ = -1;  // the block last broken, offered even when the plan shown lacks it
  std::array<char, 4096> order_{}, pieces_{}, split_{};
  std::uint32_t piecesFor_ = ~0u;
};

}  // namespace asmplan::render
