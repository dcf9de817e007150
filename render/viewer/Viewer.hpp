// The viewer's frames: the 3D product playing a storyboard, the AND/OR
// diagram beside it with the plan and the running hyperarc highlighted, and
// Dear ImGui panels, all drawn in one OSG frame on the offscreen context.
//
// The same object serves three uses: `asmplan animate` (no sidebar, fixed
// camera), `asmplan view --script` (headless, the sidebar drawn, input
// replayed from the script) and `asmplan view` in a window (input from the
// mouse and keyboard). The panels never change what is shown themselves:
// what the user asks for comes back as script lines ("plan 2", "release
// stick", "click 3"), which the application carries out and answers with
// new content, exactly as when a script asks.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/animation/Storyboard.hpp"
#include "render/gl/Image.hpp"

namespace asmplan::render {

// One representation's schedule, for the arm timeline.
struct ScheduleChart {
  struct Action {
    enum Kind { Acquire, Buffer, Retrieve, Mate };
    Kind kind = Acquire;
    std::string label;      // "cap", "h6"
    std::vector<int> arms;  // the manipulators it uses
  };
  std::string name;     // "fixed sequence"
  std::string summary;  // "9 actions, 1 put in the buffer" or why it cannot finish
  int arms = 2;
  std::vector<Action> actions;
};

// What is shown; the application sets it after each action.
struct ViewerContent {
  Storyboard storyboard;
  std::string title;              // under the product's name: "plan 1, cost 11"
  std::vector<std::string> info;  // what the last action found, a line each
  PartSet shown;                  // parts drawn (none: all)
  std::vector<std::pair<PartSet, std::array<float, 3>>> tints;  // parts drawn in a colour (RGB 0..1)
  PartSet translucent;                                          // parts drawn see-through (in their tint)
  std::vector<std::uint32_t> markedNodes;                       // diagram nodes marked
  std::string markedName;  // set: the marked nodes alone are what is at fault, named so in the legend
  std::vector<std::string> plans;  // the plan list, cheapest first
  int selectedPlan = -1;           // index into plans, -1: none
  std::vector<ScheduleChart> schedules;
  // The sidebar's fields as the action shown asked for them, so that the
  // panels say what is shown whether a click or a script asked (empty, or
  // block -1: the field as it was).
  struct Asked {
    std::string release;  // "stick", "cap+stick"
    long long block = -1;  // the broken block's node
    std::string pieces;   // what it fell into: "cap,stick"
    std::string order;    // the arrival order: "cap,stick,receptacle,handle"
    std::string split;    // "cap|stick+receptacle+handle"
  } asked;
};

struct ViewerOptions {
  int width = 1280, height = 720;
  int antialias = 2;         // supersampling factor, 1 to 4
  bool sidebar = false;      // the interactive panels (plans, repair, error, scheduling, why)
  bool split = true;         // the diagram beside the 3D view
  bool overlay = true;       // title, caption and timeline
  bool orbit = false;        // turn the 3D view slowly about the vertical with time
  double fps = 30;           // the clock step of a fixed-rate animation
  std::string panelTitle;    // without the sidebar: a text panel with content.info
  // Animations: the camera frames what the running step moves and the
  // subassembly it joins (or leaves), easing from step to step, and the
  // parts that hide a moving part are drawn translucent while it moves.
  // Otherwise the camera frames every part over the whole plan.
  bool followSteps = false;
  // The way the camera looks (unit, from the eye into the scene); zero: the
  // default three-quarter view (ProductScene::viewDirection()).
  Eigen::Vector3d viewDirection = Eigen::Vector3d::Zero();
};

enum class ViewerKey { Tab, Left, Right, Up, Down, Home, End, Delete, Backspace, Enter, Escape, Count };

// One frame's input. Coordinates in output pixels, origin at the top left.
struct ViewerInput {
  double mouseX = -1e6, mouseY = -1e6;           // off the frame: no mouse
  std::array<bool, 3> buttons{};                 // left, right, middle held
  double wheel = 0;                              // notches, up positive
  std::array<bool, static_cast<int>(ViewerKey::Count)> keys{};  // held
  bool shift = false, ctrl = false;
  std::string text;                              // characters typed (UTF-8)
};

class Viewer {
 public:
  // Throws RenderError when the machine cannot render offscreen. The product
  // and the graph must outlive the viewer.
  Viewer(const Product& p, const AndOrGraph& g, const ViewerOptions& o);
  ~Viewer();

  void setContent(ViewerContent c);  // the playhead back to 0, paused, the view framed
  const ViewerContent& content() const;
  int width() const;
  int height() const;

  void setTime(double t);  // clamped to the storyboard
  double time() const;
  void setPlaying(bool on);
  bool playing() const;
  void resetView();        // both cameras back to their framing

  // Takes one frame's input and advances the clock by dt seconds while
  // playing; lays out the panels. Call once per frame, before render().
  void update(const ViewerInput& in, double dt);
  // Draws the frame laid out by the last update() (update() with no input
  // first, when there was none). reuse: an earlier frame no longer needed,
  // whose buffer the new one takes.
  Image render(Image reuse = {});

  // What the user asked for since the last call, as script lines.
  std::vector<std::string> takeRequests();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asmplan::render
