// A window on the X display that shows the viewer's frames and collects
// the mouse and keyboard for it. The frames are drawn offscreen exactly as
// headless (OSMesa), then put into the window as images: the window needs
// no GL of its own, so one binary serves screens, Xvfb and servers alike.
// For scripted tests the window can also send itself input through the X
// server (XTest), so that the events come back as a user's would.
#pragma once

#include <memory>
#include <string>

#include "render/gl/Image.hpp"
#include "render/viewer/Viewer.hpp"

namespace asmplan::render {

class ScreenWindow {
 public:
  // Throws RenderError when there is no X display (DISPLAY unset or not
  // reachable) or it cannot show 24-bit colour.
  ScreenWindow(int width, int height, const std::string& title);
  ~ScreenWindow();
  ScreenWindow(const ScreenWindow&) = delete;
  ScreenWindow& operator=(const ScreenWindow&) = delete;

  // Reads the events that arrived into `input` (which keeps the held
  // buttons and keys between calls). A poll stops after a button press or
  // release, so that each frame sees at most one of them where it happened.
  // Returns false once the window was closed.
  bool poll(ViewerInput& input);
  // Events are waiting (the next poll would read some).
  bool pending();
  // The last poll read an event (input, a resize, an exposure).
  bool changed() const { return changed_; }

  int width() const { return width_; }
  int height() const { return height_; }  // follow the window's size after poll()

  void resize(int width, int height);
  void show(const Image& frame);  // the frame at the top left, its own size
  Image grab();                   // what the window shows, read back from the X server

  // Input through the X server, in window pixels; sync() waits until the
  // server has handled it (its events are then queued for poll()).
  void sendMotion(int x, int y);
  void sendButton(int button, bool down);  // 1 left, 2 middle, 3 right, 4/5 wheel up/down
  void sendKey(ViewerKey key, bool down);
  void sendText(const std::string& text);  // printable ASCII, shifted where the keymap needs it
  void sync();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  bool changed_ = true;
};

}  // namespace asmplan::render
