// Animations: golden frames of the three kinds of plan, the MP4 and GIF read
// back with libavformat (and by ffprobe), the PNG frames, and the errors.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "app/AnimationRequest.hpp"
#include "render/video/AnimationExport.hpp"
#include "tests/support/GoldenImage.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using test::simple_product::g;
using test::simple_product::p;

render::AnimationOptions small() {
  render::AnimationOptions o;
  o.width = 640;
  o.height = 360;
  o.fps = 10;
  return o;
}


// The rows of a frame in which something other than the background is drawn.
double drawnHeightShare(const render::Image& img) {
  int first = -1, last = -1;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* q = img.at(x, y);
      if (std::abs(q[0] - 237) + std::abs(q[1] - 240) + std::abs(q[2] - 245) > 30) {
        if (first < 0) first = y;
        last = y;
        break;
      }
    }
  return first < 0 ? 0 : static_cast<double>(last - first + 1) / img.height;
}

TEST(AnimationCamera, FollowsTheStepsSoThatThePartsFillHalfTheFrame) {
  // Mid-step and at the end of every plan of the example, the parts drawn
  // span at least half the frame's height, views of every kind.
  for (const char* spec : {"best", "2", "release:stick", "recover:cap+stick,receptacle,handle"}) {
    const auto scene = app::animationScene(g(), p(), spec);
    ASSERT_EQ(scene.reason, "") << spec;
    for (const Eigen::Vector3d& view : {Eigen::Vector3d::Zero().eval(), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1)}) {
      auto o = small();
      o.overlay = false;
      o.viewDirection = view;
      render::AnimationRenderer a(p(), g(), scene.storyboard, o);
      std::vector<double> times{scene.storyboard.duration};
      // From the top, a step along the axis moves in depth, not across the
      // frame: only the end is checked there.
      if (view.z() == 0)
        for (const StoryStep& st : scene.storyboard.steps)
          if (st.kind == StoryStep::Join || st.kind == StoryStep::Split) times.push_back((st.start + st.end) / 2);
      for (double t : times)
        EXPECT_GE(drawnHeightShare(a.frame(t)), 0.5) << spec << " at " << t << " s, view " << view.transpose();
    }
  }
}


struct Probe {
  std::string codec;
  int width = 0, height = 0;
  long frames = 0;
  double duration = 0;
};

// Decodes every frame with libavformat/libavcodec.
Probe decode(const std::string& path) {
  Probe r;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return r;
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s >= 0) {
    const AVCodecParameters* par = fmt->streams[s]->codecpar;
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    r.codec = codec ? codec->name : "";
    r.width = par->width;
    r.height = par->height;
    r.duration = fmt->duration > 0 ? static_cast<double>(fmt->duration) / AV_TIME_BASE : 0;
    AVCodecContext* dec = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(dec, par);
    avcodec_open2(dec, codec, nullptr);
    AVPacket* pkt = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto receive = [&] {
      while (avcodec_receive_frame(dec, frame) == 0) ++r.frames;
    };
    while (av_read_frame(fmt, pkt) >= 0) {
      if (pkt->stream_index == s && avcodec_send_packet(dec, pkt) == 0) receive();
      av_packet_unref(pkt);
    }
    avcodec_send_packet(dec, nullptr);
    receive();
    av_frame_free(&frame);
    av_packet_free(&pkt);
    avcodec_free_context(&dec);
  }
  avformat_close_input(&fmt);
  return r;
}

using test::shell;

TEST(AnimationExport, Mp4GifAndFrames) {
  const auto scene = app::animationScene(g(), p(), "best");
  render::AnimationRenderer a(p(), g(), scene.storyboard, small());
  const int n = a.frameCount();
  EXPECT_EQ(n, static_cast<int>(std::floor(scene.storyboard.duration * 10)) + 1);
  const auto dir = test::tempDir();

  const std::string mp4 = (dir / "best.mp4").string();
  const auto r = render::exportAnimation(a, mp4, render::AnimationOutput::Mp4);
  EXPECT_EQ(r.frames, n);
  const Probe v = decode(mp4);
  EXPECT_EQ(v.codec, r.codec == "libx264" ? "h264" : "mpeg4");
  EXPECT_EQ(v.width, 640);
  EXPECT_EQ(v.height, 360);
  EXPECT_EQ(v.frames, n);
  EXPECT_NEAR(v.duration, n / 10.0, 0.15);
  EXPECT_EQ(shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames,pix_fmt -of "
                  "csv=p=0 " + mp4 + " > " + (dir / "probe").string()),
            0);
  EXPECT_EQ(test::readFile(dir / "probe"), "yuv420p," + std::to_string(n) + "\n");

  const std::string gif = (dir / "best.gif").string();
  render::exportAnimation(a, gif, render::AnimationOutput::Gif);
  const Probe gv = decode(gif);
  EXPECT_EQ(gv.codec, "gif");
  EXPECT_EQ(gv.frames, n);
  EXPECT_EQ(gv.width, 640);

  const auto frames = dir / "frames";
  render::exportAnimation(a, frames.string() + "/", render::AnimationOutput::Frames);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(frames)) files += e.path().extension() == ".png";
  EXPECT_EQ(files, n);
  // Never over a folder that holds something; no temporary left behind.
  EXPECT_THROW(render::exportAnimation(a, frames.string() + "/", render::AnimationOutput::Frames), std::runtime_error);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(AnimationCli, PlanNumberCameraAndTheFinalLine) {
  const auto dir = test::tempDir();
  const std::string bin = std::string(ASMPLAN_BINARY) + " animate " + test::simpleProductDir().string();
  const std::string small = " --width 320 --height 180 --fps 5 --antialias 1";
  ASSERT_EQ(shell(bin + " --plan 3 --camera front" + small + " --out " + (dir / "a.gif").string() + " > " +
                  (dir / "out").string() + " 2>&1"),
            0)
      << test::readFile(dir / "out");
  const std::string out = test::readFile(dir / "out");
  EXPECT_NE(out.find("wrote " + (dir / "a.gif").string() + ": "), std::string::npos) << out;
  EXPECT_NE(out.find(" frames/s\n"), std::string::npos) << "the rate, even off a terminal: " << out;
  ASSERT_EQ(shell(bin + " --camera 30,20" + small + " --out " + (dir / "b.gif").string() + " > /dev/null 2>&1"), 0);
  for (const auto& [camera, message] : std::vector<std::pair<std::string, std::string>>{
           {"below", "expected iso, front, top, side"}, {"30,95", "the elevation is from -90 to 90 degrees"}}) {
    EXPECT_EQ(shell(bin + " --camera " + camera + small + " --out " + (dir / "c.gif").string() + " > /dev/null 2> " +
                    (dir / "err").string()),
              2);
    EXPECT_NE(test::readFile(dir / "err").find(message), std::string::npos) << test::readFile(dir / "err");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "c.gif"));
}

TEST(AnimationCli, ErrorsExitTwoAndWriteNothing) {
  const auto dir = test::tempDir();
  const std::string bin = std::string(ASMPLAN_BINARY) + " animate " + test::simpleProductDir().string();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--plan nonsense --out " + (dir / "a.mp4").string(), "expected best"},
      {"--plan release:bolt --out " + (dir / "a.mp4").string(), "unknown part"},
      {"--width 641 --out " + (dir / "a.mp4").string(), "even width and height"},
      {"--out " + (dir / "a.avi").string(), "FILE.mp4, FILE.gif"},
      {"--width 641 --out " + (dir / "no" / "a.mp4").string(), "even width and height"},  // no folder made
      {"--broken cap+stick --out " + (dir / "a.mp4").string(), "only a recovery (--plan recover:CONFIG)"},
      {"--plan recover:cap+stick,receptacle,handle --broken cap+receptacle --out " + (dir / "a.mp4").string(),
       "cuts through the block cap+stick of the configuration"},
      {"--plan recover:cap+stick,receptacle,handle --broken cap+stick --out " + (dir / "a.mp4").string(),
       "holds one block of the configuration"},
      {"--plan recover:cap,stick,receptacle,handle --broken cap+handle --out " + (dir / "a.mp4").string(),
       "is not a subassembly of the AND/OR graph"},
      {"--plan recover:cap,stick,receptacle,handle --broken cap+bolt --out " + (dir / "a.mp4").string(),
       "unknown part"},
  };
  for (const auto& [args, message] : cases) {
    const int code = shell(bin + " " + args + " > /dev/null 2> " + (dir / "err").string());
    EXPECT_EQ(code, 2) << args;
    EXPECT_NE(test::readFile(dir / "err").find(message), std::string::npos) << args << ": " << test::readFile(dir / "err");
  }
  EXPECT_EQ(shell(std::string(ASMPLAN_BINARY) + " animate --synthetic chain:3 --out " + (dir / "s.mp4").string() +
                  " > /dev/null 2>&1"),
            2);
  int left = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) left += e.path().filename() != "err";
  EXPECT_EQ(left, 0) << "nothing written";
}

// --plan none: the product as it is. The simple product with the stick's
// liaisons removed has no plan (the stick floats): the clip is written
// all the same, with the stick drawn red, and differs from the intact
// product's.
TEST(AnimationCli, PlanNoneShowsAProductThatDoesNotPlan) {
  const auto dir = test::tempDir();
  std::filesystem::copy(test::simpleProductDir(), dir / "floating", std::filesystem::copy_options::recursive);
  auto doc = nlohmann::ordered_json::parse(test::readFile(dir / "floating" / "product.json"));
  auto& liaisons = doc["liaisons"];
  for (std::size_t k = liaisons.size(); k-- > 0;)
    if (liaisons[k]["parts"][0] == "stick" || liaisons[k]["parts"][1] == "stick") liaisons.erase(k);
  test::writeFile(dir / "floating" / "product.json", doc.dump(1));
  const std::string bin = std::string(ASMPLAN_BINARY) + " animate ";
  const std::string args = " --plan none --fps 1 --width 320 --height 180 --out ";
  EXPECT_EQ(shell(bin + (dir / "floating").string() + args + (dir / "a").string() + "/ > /dev/null 2> " +
                  (dir / "err").string()),
            0);
  EXPECT_NE(test::readFile(dir / "err").find("not connected"), std::string::npos) << test::readFile(dir / "err");
  EXPECT_EQ(shell(bin + test::simpleProductDir().string() + args + (dir / "b").string() + "/ > /dev/null 2> " +
                  (dir / "err").string()),
            0);
  EXPECT_EQ(test::readFile(dir / "err"), "");
  ASSERT_TRUE(std::filesystem::exists(dir / "a" / "frame_00002.png"));
  ASSERT_TRUE(std::filesystem::exists(dir / "b" / "frame_00002.png"));
  EXPECT_NE(test::readFile(dir / "a" / "frame_00002.png"), test::readFile(dir / "b" / "frame_00002.png"));
  // Without none, no plan is still an error (exit 3) and writes nothing.
  EXPECT_EQ(shell(bin + (dir / "floating").string() + " --out " + (dir / "c.mp4").string() + " > /dev/null 2>&1"), 3);
  EXPECT_FALSE(std::filesystem::exists(dir / "c.mp4"));
}

TEST(AnimationCli, InterruptedExportLeavesNothing) {
  const auto dir = test::tempDir();
  const std::string cmd = std::string(ASMPLAN_BINARY) + " animate " + test::simpleProductDir().string() +
                          " --duration-scale 10 --out " + (dir / "long.mp4").string() + " > /dev/null 2> " +
                          (dir / "err").string();
  // Interrupt it once it is under way: its temporary file is there (on a
  // loaded machine a fixed delay could signal it before it handles signals).
  const int code = shell("(" + cmd + " & pid=$!; for i in $(seq 600); do ls " + dir.string() +
                         " | grep -q '\\.tmp-' && break; sleep 0.1; done; sleep 0.3; kill -INT $pid; wait $pid; echo $? > " +
                         (dir / "code").string() + ")");
  EXPECT_EQ(code, 0);
  EXPECT_EQ(test::readFile(dir / "code"), "130\n") << test::readFile(dir / "err");
  EXPECT_NE(test::readFile(dir / "err").find("nothing was written"), std::string::npos);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "err" || name == "code") << name << " was left behind";
  }
}

}  // namespace
}  // namespace asmplan
