#include "render/video/AnimationExport.hpp"

#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "core/support/AtomicFile.hpp"
#include "core/support/TemporaryOutput.hpp"
#include "render/gl/RenderError.hpp"
#include "render/video/VideoWriter.hpp"

namespace asmplan::render {

namespace fs = std::filesystem;

namespace {

// Frames are drawn on the calling thread and encoded on this one, through a
// queue of a few frames, so that drawing and encoding share the two cores.
class EncoderThread {
 public:
  explicit EncoderThread(VideoWriter& w) : w_(w), thread_([this] { run(); }) {}
  ~EncoderThread() {  // on an error or an interruption: stop without finishing the file
    if (!thread_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(m_);
      done_ = true;
      queue_.clear();
    }
    cv_.notify_all();
    thread_.join();
  }
  void push(Image img) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return queue_.size() < 3 || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(std::move(img));
    cv_.notify_all();
  }
  void finish() {
    {
      std::lock_guard<std::mutex> lock(m_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
    if (error_) std::rethrow_exception(error_);
    w_.finish();
  }
  // A frame already encoded, for the next one to draw into (an empty image
  // when none is back yet).
  Image spare() {
    std::lock_guard<std::mutex> lock(m_);
    if (spares_.empty()) return {};
    Image img = std::move(spares_.back());
    spares_.pop_back();
    return img;
  }

 private:
  void run() {
    while (true) {
      Image img;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        img = std::move(queue_.front());
        queue_.pop_front();
      }
      cv_.notify_all();
      try {
        w_.add(img);
        std::lock_guard<std::mutex> lock(m_);
        spares_.push_back(std::move(img));
      } catch (...) {
        std::lock_guard<std::mutex> lock(m_);
        error_ = std::current_exception();
        queue_.clear();
        cv_.notify_all();
        return;
      }
    }
  }
  VideoWriter& w_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Image> queue_;
  std::vector<Image> spares_;  // encoded frames whose buffers are drawn into again
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

fs::path temporaryBeside(const fs::path& target) {
  fs::path t = target;
  t += ".tmp-" + std::to_string(::getpid());
  return t;
}

}  // namespace

ExportResult exportAnimation(AnimationRenderer& a, const std::string& out, AnimationOutput kind,
                             const std::function<void(int, int)>& progress) {
  fs::path target = out;
  if (kind == AnimationOutput::Frames && !target.has_filename()) target = target.parent_path();
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (kind == AnimationOutput::Frames && fs::exists(target) && !(fs::is_directory(target) && fs::is_empty(target)))
    throw RenderError(target.string() + " exists and is not an empty folder: frames are never written over files");
  if (kind != AnimationOutput::Frames && fs::is_directory(target))
    throw RenderError(target.string() + " is a folder: give a file name, or end it with / for PNG frames");
  const int n = a.frameCount();
  ExportResult r;
  r.frames = n;
  std::optional<TemporaryOutput> createdFolder;  // as the file: removed unless the export succeeds
  if (fs::path created = createOutputFolders(out, parent); !created.empty()) createdFolder.emplace(created);
  TemporaryOutput tmp(temporaryBeside(target));  // removed unless the export succeeds
  if (kind == AnimationOutput::Frames) {
    if (std::error_code ec; !fs::create_directory(tmp.path(), ec) || ec)
      throw RenderError("cannot create a folder for the frames beside " + target.string() + ": " +
                        (ec ? ec.message() : "it exists"));
    r.codec = "png";
    Image img;
    for (int k = 0; k < n; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", k);
      img = a.frame(a.timeOf(k), std::move(img));
      const std::string bytes = encodePng(img);
      std::FILE* f = std::fopen((tmp.path() / name).c_str(), "wb");
      const bool written = f && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
      if (f && std::fclose(f) != 0) f = nullptr;
      if (!written || !f)
        throw RenderError("cannot write the frames of " + target.string() + " (disk full, or a file size limit?)");
      if (progress) progress(k + 1, n);
    }
  } else {
    std::vector<std::array<std::uint8_t, 3>> palette;
    if (kind == AnimationOutput::Gif) {  // one palette for the clip, from every few frames
      std::vector<Image> samples;
      for (int k = 0; k < n; k += std::max(1, n / 24)) samples.push_back(a.frame(a.timeOf(k)));
      palette = fitPalette(samples);
    }
    const Image first = a.frame(a.timeOf(0));
    std::optional<VideoWriter> w;
    try {
      w.emplace(tmp.path().string(), kind == AnimationOutput::Mp4 ? VideoFormat::Mp4 : VideoFormat::Gif, first.width,
                first.height, 1.0 / std::max(a.timeOf(1), 1e-9), palette);
    } catch (const RenderError& e) {  // named by the file the user asked for, not its temporary name
      throw RenderError("cannot write " + target.string() + ": " + e.what());
    }
    r.codec = w->codecName();
    EncoderThread encoder(*w);
    encoder.push(first);
    if (progress) progress(1, n);
    for (int k = 1; k < n; ++k) {
      encoder.push(a.frame(a.timeOf(k), encoder.spare()));
      if (progress) progress(k + 1, n);
    }
    encoder.finish();
  }
  tmp.commit([&] {
    if (kind == AnimationOutput::Frames && fs::exists(target)) fs::remove(target);  // an empty folder
    std::error_code ec;
    fs::rename(tmp.path(), target, ec);
    if (ec) throw RenderError("cannot move the finished animation into place as " + target.string() + ": " + ec.message());
  });
  if (createdFolder) createdFolder->commit([] {});
  return r;
}

}  // namespace asmplan::render
