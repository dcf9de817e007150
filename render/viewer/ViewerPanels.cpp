#include "render/viewer/ViewerPanels.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "core/animation/StoryCaption.hpp"
#include "render/picture/Style.hpp"

namespace asmplan::render {

namespace {

ImU32 imColour(const Colour& c) { return IM_COL32(c.r, c.g, c.b, c.a); }

// Text broken at spaces into lines of at most `width` pixels in the
// current font, the lines after the first indented; the last of `most`
// lines ends with an ellipsis when text is left out.
std::string wrapEntry(const std::string& text, float width, int most) {
  const std::string indent = "    ";
  std::vector<std::string> lines{""};
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find(' ', at + 1);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(at, end - at);  // with its leading space
    std::string& cur = lines.back();
    if (!cur.empty() && ImGui::CalcTextSize((cur + word).c_str()).x > width) {
      lines.push_back(indent + word.substr(word.front() == ' ' ? 1 : 0));
    } else {
      cur += word;
    }
    at = end;
  }
  if (static_cast<int>(lines.size()) > most) {
    lines.resize(static_cast<std::size_t>(most));
    std::string& last = lines.back();
    while (!last.empty() && ImGui::CalcTextSize((last + " ...").c_str()).x > width) {
      const std::size_t space = last.find_last_of(' ');
      last.resize(space == std::string::npos ? 0 : space);
    }
    while (!last.empty() && (last.back() == ' ' || last.back() == ',')) last.pop_back();
    last += " ...";
  }
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

}  // namespace

ViewerPanels::ViewerPanels(const Product& p, const AndOrGraph& g, const ViewerOptions& o, const ViewerLayout& layout)
    : p_(p), g_(g), o_(o), layout_(layout), disassembly_(hyperarcCosts(g, p, CostKind::Disassembly)) {
  std::string names;
  for (const auto& part : p.parts) names += (names.empty() ? "" : ",") + part.name;
  std::snprintf(order_.data(), order_.size(), "%s", names.c_str());
  if (p.partCount() >= 2)
    std::snprintf(split_.data(), split_.size(), "%s|%s", p.parts[0].name.c_str(),
                  p.partSetName(p.allParts().minus(PartSet::single(0))).c_str());
}

void ViewerPanels::show(const ViewerContent& c) {
  weight_ = storyWeights(c.storyboard, g_, disassembly_);
  // The fields say what was asked for.
  const ViewerContent::Asked& a = c.asked;
  if (!a.release.empty()) release_ = a.release;
  auto put = [](std::array<char, 4096>& field, const std::string& text) {
    if (!text.empty()) std::snprintf(field.data(), field.size(), "%s", text.c_str());
  };
  put(order_, a.order);
  put(split_, a.split);
  // The error panel offers the plan's subassemblies (and the block broken).
  if (a.block >= 0) askedBlock_ = a.block;
  const auto blocks = breakableBlocks(c);
  if (a.block >= 0) {
    breakBlock_ = static_cast<int>(std::find(blocks.begin(), blocks.end(), static_cast<std::uint32_t>(a.block)) - blocks.begin());
    put(pieces_, a.pieces);
    piecesFor_ = static_cast<std::uint32_t>(a.block);
  }
  breakBlock_ = std::clamp(breakBlock_, 0, std::max(0, static_cast<int>(blocks.size()) - 1));
}

// The blocks an execution error can break: the subassemblies of the
// storyboard's operations, the product first.
std::vector<std::uint32_t> ViewerPanels::breakableBlocks(const ViewerContent& c) const {
  std::vector<std::uint32_t> v{0};
  if (askedBlock_ > 0) v.push_back(static_cast<std::uint32_t>(askedBlock_));
  for (const auto& st : c.storyboard.steps) {
    if (st.kind != StoryStep::Join && st.kind != StoryStep::Split) continue;
    for (std::uint32_t n : {g_.arcParent(st.hyperarc)})
      if (std::find(v.begin(), v.end(), n) == v.end()) v.push_back(n);
    for (std::uint32_t n : g_.arcChildren(st.hyperarc))
      if (g_.nodeSize(n) >= 2 && std::find(v.begin(), v.end(), n) == v.end()) v.push_back(n);
  }
  return v;
}

// The bottom of the 3D view: caption and timeline, or the arm timelines.
float ViewerPanels::chartsHeight(const ViewerContent& c) const {
  const float line = ImGui::GetTextLineHeightWithSpacing(), lane = 15 * layout_.unit();
  float h = 2 * ImGui::GetStyle().WindowPadding.y + line;  // the legend
  for (const auto& ch : c.schedules) h += line + static_cast<float>(ch.arms) * lane + 6 * layout_.unit();
  return h;
}

double ViewerPanels::bottomShare(const ViewerContent& c) const {
  if (!o_.overlay) return 0.04;
  if (!c.schedules.empty())
    return std::min(0.7, static_cast<double>(chartsHeight(c) + 24 * layout_.unit()) / (layout_.height * layout_.s));
  return 0.2;
}

double ViewerPanels::topShare(const ViewerContent& c) const {
  if (!o_.overlay) return 0.04;
  if (o_.sidebar || c.info.empty()) return 0.12;
  return 0.12 + 0.03 + 0.03 * static_cast<double>(c.info.size() + 1);
}

bool ViewerPanels::lay(const ViewerContent& c, Playhead& play, std::vector<std::string>& requests) {
  const float H = static_cast<float>(layout_.height * layout_.s), u = layout_.unit();
  const float x0 = static_cast<float>(layout_.sidebarWidth() * layout_.s),
              x1 = x0 + static_cast<float>(layout_.viewWidth() * layout_.s);
  const ImGuiWindowFlags fixed =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings;
  // Fixed sizes: an auto-resized window would lag one frame behind its text.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float lines2 = 2 * ImGui::GetTextLineHeightWithSpacing() + 2 * style.WindowPadding.y;
  const float titleW = std::min(std::max(ImGui::CalcTextSize(p_.name.c_str()).x, ImGui::CalcTextSize(c.title.c_str()).x) +
                                    2 * style.WindowPadding.x + 2 * u,
                                x1 - x0 - 32 * u);
  ImGui::SetNextWindowPos(ImVec2(x0 + 16 * u, 14 * u));
  ImGui::SetNextWindowSize(ImVec2(titleW, lines2));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("title", nullptr, fixed);
  ImGui::TextUnformatted(p_.name.c_str());
  if (!c.title.empty()) ImGui::TextDisabled("%s", c.title.c_str());
  ImGui::End();
  if (!o_.sidebar && !c.info.empty()) infoPanel(c, x0 + 16 * u, 14 * u + lines2 + 8 * u, x1 - x0 - 32 * u);
  if (!c.schedules.empty()) armTimelines(c, x0, x1, H);
  else captionAndTimeline(c, play, x0, x1, H, lines2);
  return o_.sidebar && sidebar(c, play, requests);
}

void ViewerPanels::infoPanel(const ViewerContent& c, float x, float y, float maxW) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float u = layout_.unit();
  float wide = ImGui::CalcTextSize(o_.panelTitle.c_str()).x;
  for (const auto& l : c.info) wide = std::max(wide, ImGui::CalcTextSize(l.c_str()).x);
  const float w = std::min(wide + 2 * style.WindowPadding.x + 4 * u, maxW);
  const float h = static_cast<float>(c.info.size() + 1) * ImGui::GetTextLineHeightWithSpacing() +
                  2 * style.WindowPadding.y + style.ItemSpacing.y;
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted(o_.panelTitle.c_str());
  ImGui::Separator();
  for (const auto& l : c.info) ImGui::TextUnformatted(l.c_str());
  ImGui::End();
}

void ViewerPanels::captionAndTimeline(const ViewerContent& c, Playhead& play, float x0, float x1, float H, float lines2) {
  const float u = layout_.unit();
  const Storyboard& sb = c.storyboard;
  // The step's weight goes to the second line when the first is too long;
  // a caption still too long wraps, the box growing upwards to hold it.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float boxW = x1 - x0 - 32 * u, textW = boxW - 2 * style.WindowPadding.x;
  std::string first = storyCaption(sb, g_, p_, weight_, play.now), weightText;
  const std::size_t cut = first.rfind("  (weight ");
  if (cut != std::string::npos && ImGui::CalcTextSize(first.c_str()).x > textW) {
    weightText = first.substr(cut + 3, first.size() - cut - 4) + "   ";
    first.resize(cut);
  }
  const float extra = std::max(0.0f, ImGui::CalcTextSize(first.c_str(), nullptr, false, textW).y -
                                         ImGui::GetTextLineHeight());
  ImGui::SetNextWindowPos(ImVec2(x0 + 16 * u, H - 38 * u - lines2 - extra));
  ImGui::SetNextWindowSize(ImVec2(boxW, lines2 + extra));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("caption", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + textW);
  ImGui::TextUnformatted(first.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TextDisabled("%scost so far %lld   t = %.1f s of %.1f s", weightText.c_str(), costSoFar(sb, weight_, play.now), play.now, sb.duration);
  ImGui::End();
  // Timeline: one bar per step on its time span, the playhead over it. With
  // the sidebar, pressing or dragging on it moves the playhead.
  const float a0 = x0 + 16 * u, a1 = x1 - 16 * u, y0 = H - 30 * u, y1 = H - 14 * u;
  const double T = std::max(sb.duration, 1e-9);
  if (o_.sidebar) {
    ImGui::SetNextWindowPos(ImVec2(a0, y0 - 4 * u));
    ImGui::SetNextWindowSize(ImVec2(a1 - a0, y1 - y0 + 8 * u));
    ImGui::SetNextWindowBgAlpha(0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("timeline", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBackground);
    ImGui::InvisibleButton("scrub", ImVec2(a1 - a0, y1 - y0 + 8 * u));
    if (ImGui::IsItemActive()) {
      play.now = std::clamp((ImGui::GetIO().MousePos.x - a0) / (a1 - a0), 0.0f, 1.0f) * sb.duration;
      play.playing = false;
    }
    ImGui::End();
    ImGui::PopStyleVar();
  }
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->AddRectFilled(ImVec2(a0, y0), ImVec2(a1, y1), imColour(style::kTrack), 4 * u);
  int lane = 0;
  for (const auto& st : sb.steps) {
    const float a = a0 + static_cast<float>((a1 - a0) * st.start / T), b = a0 + static_cast<float>((a1 - a0) * st.end / T);
    const bool on = play.now >= st.start && play.now < st.end, done = play.now >= st.end;
    const ImU32 col = imColour(on ? style::kStepRunning : done ? style::kStepDone : style::kStepToCome);
    const float ya = y0 + 3 * u + static_cast<float>(lane % 2) * 5 * u;
    dl->AddRectFilled(ImVec2(a, ya), ImVec2(std::max(b, a + 2 * u), ya + 5 * u), col, 2 * u);
    ++lane;
  }
  const float px = a0 + static_cast<float>((a1 - a0) * play.now / T);
  dl->AddLine(ImVec2(px, y0 - 3 * u), ImVec2(px, y1 + 3 * u), imColour(style::kInk), 2 * u);
}

// One chart per plan representation: a lane per arm, a box per action
// (a mate spans the arms it joins), in the order the actions happen.
void ViewerPanels::armTimelines(const ViewerContent& c, float x0, float x1, float H) {
  const float u = layout_.unit(), h = chartsHeight(c), w = x1 - x0 - 32 * u;
  ImGui::SetNextWindowPos(ImVec2(x0 + 16 * u, H - 16 * u - h));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("arms", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float lane = 15 * u, labelW = ImGui::CalcTextSize("arm 2 ").x;
  const float inner = ImGui::GetContentRegionAvail().x, room = inner - labelW;
  ImFont* font = ImGui::GetFont();
  const float pad = 4 * u;
  auto textWidth = [&](float size, const std::string& t) { return font->CalcTextSizeA(size, 1e9f, 0.0f, t.c_str()).x; };
  // Each box as wide as its label in small type, the charts on one scale:
  // a long chart takes smaller type (down to 0.55 of the text), and only
  // then are the boxes narrowed and the labels cut.
  auto longest = [&](float size) {
    float most = 0;
    for (const auto& ch : c.schedules) {
      float total = 0;
      for (const auto& act : ch.actions) total += textWidth(size, act.label) + pad;
      most = std::max(most, total);
    }
    return most;
  };
  const float smallest = ImGui::GetFontSize() * 0.55f;
  float size = ImGui::GetFontSize() * 0.8f;
  for (int k = 0; k < 4 && size > smallest && longest(size) > room; ++k)
    size = std::max(smallest, size * room / longest(size) * 0.98f);
  const float fit = std::min(1.0f, room / longest(size));
  for (const auto& ch : c.schedules) {
    ImGui::Text("%s: %s", ch.name.c_str(), ch.summary.c_str());
    const ImVec2 at = ImGui::GetCursorScreenPos();
    for (int a = 0; a < ch.arms; ++a) {
      const float y = at.y + static_cast<float>(a) * lane;
      dl->AddText(ImVec2(at.x, y + (lane - ImGui::GetFontSize()) / 2), imColour(style::kNote),
                  ("arm " + std::to_string(a + 1)).c_str());
      dl->AddLine(ImVec2(at.x + labelW, y + lane - 1), ImVec2(at.x + inner, y + lane - 1), imColour(style::kLane));
    }
    float x = at.x + labelW;
    for (const auto& act : ch.actions) {
      const float cell = (textWidth(size, act.label) + pad) * fit;
      x += cell;
      if (act.arms.empty()) continue;
      const auto [lo, hi] = std::minmax_element(act.arms.begin(), act.arms.end());
      const float bx = x - cell + 1, bw = cell - 2;
      const float by = at.y + static_cast<float>(*lo) * lane + 1, bh = static_cast<float>(*hi - *lo + 1) * lane - 3;
      dl->AddRectFilled(ImVec2(bx, by), ImVec2(bx + bw, by + bh), imColour(style::kActions[act.kind]), 3 * u);
      std::string label = act.label;  // cut only when the chart is too long for the smallest type
      while (!label.empty() && textWidth(size, label) > bw - u) label.pop_back();
      if (!label.empty())
        dl->AddText(font, size, ImVec2(bx + (bw - textWidth(size, label)) / 2, by + (bh - size) / 2),
                    imColour(style::kWhite), label.c_str());
    }
    ImGui::Dummy(ImVec2(inner, static_cast<float>(ch.arms) * lane + 6 * u - ImGui::GetStyle().ItemSpacing.y));
  }
  // Legend.
  const char* names[4] = {"acquire", "buffer", "retrieve", "mate"};
  for (int k = 0; k < 4; ++k) {
    if (k) ImGui::SameLine();
    const ImVec2 q = ImGui::GetCursorScreenPos();
    const float side = ImGui::GetFontSize() * 0.8f;
    dl->AddRectFilled(ImVec2(q.x, q.y + (ImGui::GetFontSize() - side) / 2),
                      ImVec2(q.x + side, q.y + (ImGui::GetFontSize() + side) / 2), imColour(style::kActions[static_cast<std::size_t>(k)]), 2 * u);
    ImGui::Dummy(ImVec2(side + 2 * u, ImGui::GetFontSize()));
    ImGui::SameLine();
    ImGui::TextUnformatted(names[k]);
  }
  ImGui::End();
}

bool ViewerPanels::sidebar(const ViewerContent& c, Playhead& play, std::vector<std::string>& requests) {
  const float S = static_cast<float>(layout_.sidebarWidth() * layout_.s), H = static_cast<float>(layout_.height * layout_.s);
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(S, H));
  ImGui::Begin("asmplan view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  const float wide = ImGui::GetContentRegionAvail().x;
  if (ImGui::CollapsingHeader("Plans", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (std::size_t k = 0; k < c.plans.size(); ++k) {
      // A line each (the panels below keep their places), cut at a word
      // with an ellipsis; the whole text shows under the mouse.
      const std::string text = wrapEntry(c.plans[k], wide, 1);
      ImGui::PushID(static_cast<int>(k));
      if (ImGui::Selectable(text.c_str(), static_cast<int>(k) == c.selectedPlan))
        requests.push_back("plan " + std::to_string(k + 1));
      if (text != c.plans[k] && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.plans[k].c_str());
      ImGui::PopID();
    }
    if (ImGui::Button(play.playing ? "Pause" : "Play")) {
      if (!play.playing && play.now >= c.storyboard.duration) play.now = 0;
      play.playing = !play.playing;
    }
    ImGui::SameLine();
    float t = static_cast<float>(play.now);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    if (ImGui::SliderFloat("##time", &t, 0.0f, static_cast<float>(std::max(c.storyboard.duration, 0.0)), "%.1f s")) {
      play.now = t;
      play.playing = false;
    }
  }
  if (ImGui::CollapsingHeader("Repair: release a part", ImGuiTreeNodeFlags_DefaultOpen) && p_.partCount() > 0) {
    if (release_.empty()) release_ = p_.parts[0].name;
    ImGui::SetNextItemWidth(wide * 0.6f);
    if (ImGui::BeginCombo("##part", release_.c_str())) {
      for (const Part& part : p_.parts)
        if (ImGui::Selectable(part.name.c_str(), part.name == release_)) release_ = part.name;
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("Release")) requests.push_back("release " + release_);
  }
  if (ImGui::CollapsingHeader("Execution error: break a block", ImGuiTreeNodeFlags_DefaultOpen)) {
    const auto blocks = breakableBlocks(c);
    breakBlock_ = std::clamp(breakBlock_, 0, static_cast<int>(blocks.size()) - 1);
    const std::uint32_t block = blocks[static_cast<std::size_t>(breakBlock_)];
    ImGui::SetNextItemWidth(wide);
    if (ImGui::BeginCombo("##block", g_.nodeName(block).c_str())) {
      for (std::size_t k = 0; k < blocks.size(); ++k)
        if (ImGui::Selectable(g_.nodeName(blocks[k]).c_str(), static_cast<int>(k) == breakBlock_)) breakBlock_ = static_cast<int>(k);
      ImGui::EndCombo();
    }
    const std::uint32_t chosen = blocks[static_cast<std::size_t>(breakBlock_)];
    if (piecesFor_ != chosen) {  // every part on its own, to start with
      std::string all;
      g_.nodeParts(chosen).forEach([&](int i) { all += (all.empty() ? "" : ",") + p_.parts[static_cast<std::size_t>(i)].name; });
      std::snprintf(pieces_.data(), pieces_.size(), "%s", all.c_str());
      piecesFor_ = chosen;
    }
    ImGui::SetNextItemWidth(wide * 0.7f);
    ImGui::InputText("##pieces", pieces_.data(), pieces_.size());
    ImGui::SameLine();
    if (ImGui::Button("Break")) requests.push_back("break " + g_.nodeName(chosen) + " into " + std::string(pieces_.data()));
  }
  if (ImGui::CollapsingHeader("Scheduling: arrival order", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(wide);
    ImGui::InputText("##order", order_.data(), order_.size());
    if (ImGui::Button("Schedule")) requests.push_back("schedule " + std::string(order_.data()));
    ImGui::SameLine();
    if (ImGui::Button("Random order")) requests.push_back("schedule random " + std::to_string(seed_++));
  }
  if (ImGui::CollapsingHeader("Why: is a split feasible?", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(wide * 0.7f);
    ImGui::InputText("##split", split_.data(), split_.size());
    ImGui::SameLine();
    if (ImGui::Button("Explain")) requests.push_back("explain " + std::string(split_.data()));
  }
  ImGui::Separator();
  const bool reset = ImGui::Button("Reset view");
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted("3D: drag to orbit, right-drag to pan, wheel to zoom. Diagram: drag, wheel, click a node.");
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
  // What the last action found, last: the controls above never move.
  ImGui::Separator();
  ImGui::PushTextWrapPos(0.0f);
  for (const auto& l : c.info) ImGui::TextUnformatted(l.c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
  return reset;
}

}  // namespace asmplan::render
