#include "render/viewer/ScreenWindow.hpp"

#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

#include <X11/XKBlib.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

#include "render/gl/RenderError.hpp"

namespace asmplan::render {

namespace {

int shiftOf(unsigned long mask) {
  int s = 0;
  while (mask && !(mask & 1)) mask >>= 1, ++s;
  return s;
}

bool keyOf(KeySym k, ViewerKey& out) {
  switch (k) {
    case XK_Tab: out = ViewerKey::Tab; return true;
    case XK_Left: out = ViewerKey::Left; return true;
    case XK_Right: out = ViewerKey::Right; return true;
    case XK_Up: out = ViewerKey::Up; return true;
    case XK_Down: out = ViewerKey::Down; return true;
    case XK_Home: out = ViewerKey::Home; return true;
    case XK_End: out = ViewerKey::End; return true;
    case XK_Delete: out = ViewerKey::Delete; return true;
    case XK_BackSpace: out = ViewerKey::Backspace; return true;
    case XK_Return: case XK_KP_Enter: out = ViewerKey::Enter; return true;
    case XK_Escape: out = ViewerKey::Escape; return true;
    default: return false;
  }
}

}  // namespace

struct ScreenWindow::Impl {
  Display* display = nullptr;
  Window window = 0;
  GC gc = nullptr;
  Visual* visual = nullptr;
  int depth = 0;
  Atom deleteMessage = 0;
  bool closed = false, xtest = false;
  std::vector<char> pixels;  // the frame in the server's pixel format
  int rs = 16, gs = 8, bs = 0;
};

ScreenWindow::ScreenWindow(int width, int height, const std::string& title)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  Impl& x = *impl_;
  x.display = XOpenDisplay(nullptr);
  if (!x.display) {
    const char* name = std::getenv("DISPLAY");
    throw RenderError(std::string("cannot open the X display") + (name ? " \"" + std::string(name) + "\"" : " (DISPLAY is not set)") +
                      ": run on a desktop, under xvfb-run, or headless with --script and --out");
  }
  const int screen = DefaultScreen(x.display);
  x.visual = DefaultVisual(x.display, screen);
  x.depth = DefaultDepth(x.display, screen);
  if ((x.depth != 24 && x.depth != 32) || x.visual->c_class != TrueColor) {
    XCloseDisplay(x.display);
    throw RenderError("the X display shows " + std::to_string(x.depth) + "-bit colour; the viewer needs 24-bit true colour");
  }
  x.rs = shiftOf(x.visual->red_mask), x.gs = shiftOf(x.visual->green_mask), x.bs = shiftOf(x.visual->blue_mask);
  x.window = XCreateSimpleWindow(x.display, RootWindow(x.display, screen), 0, 0, static_cast<unsigned>(width),
                                 static_cast<unsigned>(height), 0, BlackPixel(x.display, screen), WhitePixel(x.display, screen));
  XStoreName(x.display, x.window, title.c_str());
  XSelectInput(x.display, x.window,
               ExposureMask | KeyPressMask | KeyReleaseMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask |
                   StructureNotifyMask | LeaveWindowMask);
  x.deleteMessage = XInternAtom(x.display, "WM_DELETE_WINDOW", False);
  XSetWMProtocols(x.display, x.window, &x.deleteMessage, 1);
  Bool detectable = False;
  XkbSetDetectableAutoRepeat(x.display, True, &detectable);  // held keys: no release between repeats
  x.gc = XCreateGC(x.display, x.window, 0, nullptr);
  XMapWindow(x.display, x.window);
  for (XEvent e;;) {  // shown before the first frame
    XWindowEvent(x.display, x.window, StructureNotifyMask, &e);
    if (e.type == MapNotify) break;
  }
  int event = 0, error = 0, major = 0, minor = 0;
  x.xtest = XTestQueryExtension(x.display, &event, &error, &major, &minor);
}

ScreenWindow::~ScreenWindow() {
  if (impl_->display) {
    XFreeGC(impl_->display, impl_->gc);
    XDestroyWindow(impl_->display, impl_->window);
    XCloseDisplay(impl_->display);
  }
}

bool ScreenWindow::pending() { return XPending(impl_->display) > 0; }

bool ScreenWindow::poll(ViewerInput& in) {
  Impl& x = *impl_;
  in.wheel = 0;
  in.text.clear();
  changed_ = false;
  while (!x.closed && XPending(x.display) > 0) {
    XEvent e;
    XNextEvent(x.display, &e);
    changed_ = true;
    switch (e.type) {
      case MotionNotify:
        in.mouseX = e.xmotion.x, in.mouseY = e.xmotion.y;
        break;
      case LeaveNotify:
        if (!in.buttons[0] && !in.buttons[1] && !in.buttons[2]) in.mouseX = in.mouseY = -1e6;
        break;
      case ButtonPress:
      case ButtonRelease: {
        const bool down = e.type == ButtonPress;
        in.mouseX = e.xbutton.x, in.mouseY = e.xbutton.y;
        const unsigned b = e.xbutton.button;
        if (b == 4 || b == 5) {
          if (down) in.wheel += b == 4 ? 1 : -1;
          break;
        }
        const int index = b == 1 ? 0 : b == 3 ? 1 : b == 2 ? 2 : -1;
        if (index < 0) break;
        in.buttons[static_cast<std::size_t>(index)] = down;
        in.shift = e.xbutton.state & ShiftMask;
        in.ctrl = e.xbutton.state & ControlMask;
        return true;  // one press or release a frame
      }
      case KeyPress:
      case KeyRelease: {
        const bool down = e.type == KeyPress;
        char text[32] = {};
        KeySym sym = 0;
        const int n = XLookupString(&e.xkey, text, sizeof text - 1, &sym, nullptr);
        in.shift = e.xkey.state & ShiftMask;
        in.ctrl = e.xkey.state & ControlMask;
        ViewerKey k;
        if (keyOf(sym, k)) {
          in.keys[static_cast<std::size_t>(k)] = down;
          return true;  // one key change a frame
        }
        if (down && n > 0 && static_cast<unsigned char>(text[0]) >= 32 && text[0] != 127) in.text.append(text, static_cast<std::size_t>(n));
        break;
      }
      case ConfigureNotify:
        width_ = e.xconfigure.width, height_ = e.xconfigure.height;
        break;
      case ClientMessage:
        if (static_cast<Atom>(e.xclient.data.l[0]) == x.deleteMessage) x.closed = true;
        break;
      default:
        break;
    }
  }
  return !x.closed;
}

void ScreenWindow::resize(int width, int height) {
  XResizeWindow(impl_->display, impl_->window, static_cast<unsigned>(width), static_cast<unsigned>(height));
  XSync(impl_->display, False);
  width_ = width, height_ = height;
}

void ScreenWindow::show(const Image& f) {
  Impl& x = *impl_;
  x.pixels.resize(static_cast<std::size_t>(f.width) * f.height * 4);
  auto* out = reinterpret_cast<std::uint32_t*>(x.pixels.data());
  for (std::size_t i = 0, n = static_cast<std::size_t>(f.width) * f.height; i < n; ++i) {
    const std::uint8_t* c = &f.rgba[i * 4];
    out[i] = (static_cast<std::uint32_t>(c[0]) << x.rs) | (static_cast<std::uint32_t>(c[1]) << x.gs) |
             (static_cast<std::uint32_t>(c[2]) << x.bs);
  }
  XImage* image = XCreateImage(x.display, x.visual, static_cast<unsigned>(x.depth), ZPixmap, 0, x.pixels.data(),
                               static_cast<unsigned>(f.width), static_cast<unsigned>(f.height), 32, 0);
  if (!image) throw RenderError("cannot make an X image of " + std::to_string(f.width) + "x" + std::to_string(f.height));
  image->byte_order = LSBFirst;  // our words, in our byte order
#if __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  image->byte_order = MSBFirst;
#endif
  XPutImage(x.display, x.window, x.gc, image, 0, 0, 0, 0, static_cast<unsigned>(f.width), static_cast<unsigned>(f.height));
  image->data = nullptr;  // ours, not Xlib's
  XDestroyImage(image);
  XFlush(x.display);
}

Image ScreenWindow::grab() {
  Impl& x = *impl_;
  XSync(x.display, False);
  XImage* image = XGetImage(x.display, x.window, 0, 0, static_cast<unsigned>(width_), static_cast<unsigned>(height_), AllPlanes, ZPixmap);
  if (!image) throw RenderError("cannot read the window's contents back from the X server");
  Image out(width_, height_);
  for (int y = 0; y < height_; ++y)
    for (int i = 0; i < width_; ++i) {
      const unsigned long v = XGetPixel(image, i, y);
      std::uint8_t* c = out.at(i, y);
      c[0] = static_cast<std::uint8_t>(v >> x.rs), c[1] = static_cast<std::uint8_t>(v >> x.gs),
      c[2] = static_cast<std::uint8_t>(v >> x.bs), c[3] = 255;
    }
  XDestroyImage(image);
  return out;
}

void ScreenWindow::sendMotion(int wx, int wy) {
  Impl& x = *impl_;
  if (!x.xtest) throw RenderError("the X server has no XTest extension to send input with");
  int rx = 0, ry = 0;
  Window child;
  XTranslateCoordinates(x.display, x.window, DefaultRootWindow(x.display), wx, wy, &rx, &ry, &child);
  XTestFakeMotionEvent(x.display, DefaultScreen(x.display), rx, ry, CurrentTime);
}

void ScreenWindow::sendButton(int button, bool down) {
  Impl& x = *impl_;
  if (!x.xtest) throw RenderError("the X server has no XTest extension to send input with");
  XTestFakeButtonEvent(x.display, static_cast<unsigned>(button), down ? True : False, CurrentTime);
}

void ScreenWindow::sendKey(ViewerKey key, bool down) {
  Impl& x = *impl_;
  if (!x.xtest) throw RenderError("the X server has no XTest extension to send input with");
  static const std::pair<ViewerKey, KeySym> syms[] = {
      {ViewerKey::Tab, XK_Tab},       {ViewerKey::Left, XK_Left},           {ViewerKey::Right, XK_Right},
      {ViewerKey::Up, XK_Up},         {ViewerKey::Down, XK_Down},           {ViewerKey::Home, XK_Home},
      {ViewerKey::End, XK_End},       {ViewerKey::Delete, XK_Delete},       {ViewerKey::Backspace, XK_BackSpace},
      {ViewerKey::Enter, XK_Return},  {ViewerKey::Escape, XK_Escape}};
  for (const auto& [k, sym] : syms)
    if (k == key) XTestFakeKeyEvent(x.display, XKeysymToKeycode(x.display, sym), down ? True : False, CurrentTime);
}

void ScreenWindow::sendText(const std::string& text) {
  Impl& x = *impl_;
  if (!x.xtest) throw RenderError("the X server has no XTest extension to send input with");
  const KeyCode shift = XKeysymToKeycode(x.display, XK_Shift_L);
  for (unsigned char ch : text) {
    if (ch < 32 || ch > 126) throw RenderError("only printable ASCII can be typed into the window");
    const KeySym sym = ch;  // Latin-1 keysyms are the characters' codes
    const KeyCode code = XKeysymToKeycode(x.display, sym);
    if (code == 0) throw RenderError(std::string("the keyboard map has no key for '") + static_cast<char>(ch) + "'");
    const bool shifted = XkbKeycodeToKeysym(x.display, code, 0, 0) != sym;
    if (shifted) XTestFakeKeyEvent(x.display, shift, True, CurrentTime);
    XTestFakeKeyEvent(x.display, code, True, CurrentTime);
    XTestFakeKeyEvent(x.display, code, False, CurrentTime);
    if (shifted) XTestFakeKeyEvent(x.display, shift, False, CurrentTime);
  }
}

void ScreenWindow::sync() { XSync(impl_->display, False); }

}  // namespace asmplan::render
