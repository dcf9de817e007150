#include "render/video/VideoWriter.hpp"

#include <algorithm>
#include <cstring>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "render/gl/RenderError.hpp"

namespace asmplan::render {

namespace {

std::string averror(int e) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(e, buf, sizeof buf);
  return buf;
}

}  // namespace

std::vector<std::array<std::uint8_t, 3>> fitPalette(const std::vector<Image>& samples, int colours) {
  // Median cut over a thinned set of pixels.
  std::vector<std::array<std::uint8_t, 3>> px;
  for (const auto& img : samples) {
    const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
    const std::size_t step = std::max<std::size_t>(1, n / 60000);
    for (std::size_t i = 0; i < n; i += step) px.push_back({img.rgba[i * 4], img.rgba[i * 4 + 1], img.rgba[i * 4 + 2]});
  }
  if (px.empty()) px.push_back({0, 0, 0});
  // Boxes are ranges of px, each with its channels' ranges, found once:
  // only the box that is split has its pixels moved.
  struct Box {
    std::size_t lo, hi;
    int range[3];
  };
  auto box = [&](std::size_t lo, std::size_t hi) {
    Box b{lo, hi, {0, 0, 0}};
    int mn[3] = {255, 255, 255}, mx[3] = {0, 0, 0};
    for (std::size_t i = lo; i < hi; ++i)
      for (int c = 0; c < 3; ++c) mn[c] = std::min<int>(mn[c], px[i][c]), mx[c] = std::max<int>(mx[c], px[i][c]);
    for (int c = 0; c < 3; ++c) b.range[c] = mx[c] - mn[c];
    return b;
  };
  std::vector<Box> boxes{box(0, px.size())};
  while (static_cast<int>(boxes.size()) < colours) {
    // Split the box with the widest channel range (that has 2+ pixels).
    int best = -1, bestChannel = 0, bestRange = -1;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (boxes[b].hi - boxes[b].lo < 2) continue;
      for (int c = 0; c < 3; ++c)
        if (boxes[b].range[c] > bestRange) bestRange = boxes[b].range[c], best = static_cast<int>(b), bestChannel = c;
    }
    if (best < 0 || bestRange <= 0) break;
    const std::size_t lo = boxes[static_cast<std::size_t>(best)].lo, hi = boxes[static_cast<std::size_t>(best)].hi;
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(px.begin() + static_cast<std::ptrdiff_t>(lo), px.begin() + static_cast<std::ptrdiff_t>(mid),
                     px.begin() + static_cast<std::ptrdiff_t>(hi),
                     [c = bestChannel](const auto& a, const auto& b) { return a[c] < b[c]; });
    boxes[static_cast<std::size_t>(best)] = box(lo, mid);
    boxes.push_back(box(mid, hi));
  }
  std::vector<std::array<std::uint8_t, 3>> pal;
  for (const Box& b : boxes) {
    long sum[3] = {0, 0, 0};
    for (std::size_t i = b.lo; i < b.hi; ++i)
      for (int c = 0; c < 3; ++c) sum[c] += px[i][c];
    const long n = static_cast<long>(std::max<std::size_t>(1, b.hi - b.lo));
    pal.push_back({static_cast<std::uint8_t>(sum[0] / n), static_cast<std::uint8_t>(sum[1] / n),
                   static_cast<std::uint8_t>(sum[2] / n)});
  }
  while (pal.size() < 256) pal.push_back(pal.back());
  return pal;
}

struct VideoWriter::Impl {
  VideoFormat format;
  int width, height;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::int64_t next = 0;
  bool finished = false;
  std::vector<std::array<std::uint8_t, 3>> palette;
  std::vector<std::uint8_t> lookup;  // 5 bits a channel -> nearest palette index
  std::string codec;

  void drain(bool flush) {
    if (flush) avcodec_send_frame(enc, nullptr);
    while (true) {
      const int r = avcodec_receive_packet(enc, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) throw RenderError("video encoding failed: " + averror(r));
      if (packet->duration == 0) packet->duration = 1;  // one frame: the last one is then kept whole
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(fmt, packet);
      av_packet_unref(packet);
      if (w < 0) throw RenderError("cannot write the video: " + averror(w));
    }
  }

  void buildLookup() {
    lookup.assign(32 * 32 * 32, 0);
    for (int r = 0; r < 32; ++r)
      for (int g = 0; g < 32; ++g)
        for (int b = 0; b < 32; ++b) {
          const int R = r * 8 + 4, G = g * 8 + 4, B = b * 8 + 4;
          int best = 0, bestD = 1 << 30;
          for (int k = 0; k < 256; ++k) {
            const int dr = R - palette[k][0], dg = G - palette[k][1], db = B - palette[k][2];
            const int d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
            if (d < bestD) bestD = d, best = k;
          }
          lookup[static_cast<std::size_t>((r << 10) | (g << 5) | b)] = static_cast<std::uint8_t>(best);
        }
  }

  ~Impl() {
    if (sws) sws_freeContext(sws);
    if (frame) av_frame_free(&frame);
    if (packet) av_packet_free(&packet);
    if (enc) avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, VideoFormat format, int width, int height, double fps,
                         std::vector<std::array<std::uint8_t, 3>> palette)
    : impl_(std::make_unique<Impl>()) {
  av_log_set_level(AV_LOG_ERROR);  // the encoders' chatter is not for the user
  Impl& m = *impl_;
  m.format = format;
  m.width = width;
  m.height = height;
  if (format == VideoFormat::Mp4 && (width % 2 || height % 2))
    throw RenderError("an MP4 (H.264, yuv420p) needs an even width and height, got " + std::to_string(width) + "x" +
                      std::to_string(height));
  const AVCodec* codec = nullptr;
  if (format == VideoFormat::Mp4) {
    codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  } else {
    codec = avcodec_find_encoder(AV_CODEC_ID_GIF);
  }
  if (!codec) throw RenderError("FFmpeg has no encoder for this format");
  m.codec = codec->name;
  const char* container = format == VideoFormat::Mp4 ? "mp4" : "gif";
  if (avformat_alloc_output_context2(&m.fmt, nullptr, container, path.c_str()) < 0 || !m.fmt)
    throw RenderError(std::string("FFmpeg cannot write ") + container);
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.enc = avcodec_alloc_context3(codec);
  m.packet = av_packet_alloc();
  m.frame = av_frame_alloc();
  if (!m.stream || !m.enc || !m.packet || !m.frame) throw RenderError("out of memory for the video encoder");
  const AVRational rate = av_d2q(fps, 1000);
  m.enc->width = width;
  m.enc->height = height;
  m.enc->time_base = av_inv_q(rate);
  m.enc->framerate = rate;
  m.enc->thread_count = 2;  // pinned: the same bytes on every run
  if (format == VideoFormat::Mp4) {
    m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
    m.enc->gop_size = std::max(1, static_cast<int>(fps * 2));
    if (m.codec == "libx264") {
      av_opt_set(m.enc->priv_data, "preset", "veryfast", 0);
      av_opt_set(m.enc->priv_data, "crf", "20", 0);
    } else {
      m.enc->bit_rate = 4000000;
    }
  } else {
    m.enc->pix_fmt = AV_PIX_FMT_PAL8;
    m.palette = palette.empty() ? std::vector<std::array<std::uint8_t, 3>>(256, {0, 0, 0}) : std::move(palette);
    m.palette.resize(256, m.palette.back());
    m.buildLookup();
  }
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (int r = avcodec_open2(m.enc, codec, nullptr); r < 0) throw RenderError("cannot open the video encoder: " + averror(r));
  avcodec_parameters_from_context(m.stream->codecpar, m.enc);
  m.stream->time_base = m.enc->time_base;
  if (int r = avio_open(&m.fmt->pb, path.c_str(), AVIO_FLAG_WRITE); r < 0)
    throw RenderError("cannot create the file: " + averror(r));
  if (int r = avformat_write_header(m.fmt, nullptr); r < 0) throw RenderError("cannot write the video header: " + averror(r));
  m.frame->format = m.enc->pix_fmt;
  m.frame->width = width;
  m.frame->height = height;
  if (av_frame_get_buffer(m.frame, 0) < 0) throw RenderError("out of memory for a video frame");
  if (format == VideoFormat::Mp4) {
    m.sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr,
                           nullptr, nullptr);
    if (!m.sws) throw RenderError("cannot convert RGBA to YUV");
  }
}

VideoWriter::~VideoWriter() = default;

std::string VideoWriter::codecName() const { return impl_->codec; }

void VideoWriter::add(const Image& img) {
  Impl& m = *impl_;
  if (img.width != m.width || img.height != m.height) throw std::invalid_argument("VideoWriter: frame size changed");
  if (av_frame_make_writable(m.frame) < 0) throw RenderError("video frame not writable");
  if (m.format == VideoFormat::Mp4) {
    const std::uint8_t* src[1] = {img.rgba.data()};
    const int stride[1] = {img.width * 4};
    sws_scale(m.sws, src, stride, 0, img.height, m.frame->data, m.frame->linesize);
  } else {
    static const int bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    for (int y = 0; y < img.height; ++y) {
      std::uint8_t* row = m.frame->data[0] + static_cast<std::ptrdiff_t>(y) * m.frame->linesize[0];
      for (int x = 0; x < img.width; ++x) {
        const std::uint8_t* p = img.at(x, y);
        // Flat areas whose colour the palette holds stay flat; the rest is
        // dithered with a fixed pattern, which does not crawl between frames.
        const std::uint8_t plain = m.lookup[static_cast<std::size_t>(((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3))];
        const auto& c = m.palette[plain];
        if (std::abs(c[0] - p[0]) <= 4 && std::abs(c[1] - p[1]) <= 4 && std::abs(c[2] - p[2]) <= 4) {
          row[x] = plain;
          continue;
        }
        const int d = (bayer[y & 3][x & 3] - 8);  // -8..7: a quarter of a 5-bit step either way
        auto q = [&](int v) { return std::clamp((v + d) >> 3, 0, 31); };
        row[x] = m.lookup[static_cast<std::size_t>((q(p[0]) << 10) | (q(p[1]) << 5) | q(p[2]))];
      }
    }
    auto* pal = reinterpret_cast<std::uint32_t*>(m.frame->data[1]);
    for (int k = 0; k < 256; ++k)
      pal[k] = (0xFFu << 24) | (static_cast<std::uint32_t>(m.palette[k][0]) << 16) |
               (static_cast<std::uint32_t>(m.palette[k][1]) << 8) | m.palette[k][2];
  }
  m.frame->pts = m.next++;
  if (int r = avcodec_send_frame(m.enc, m.frame); r < 0) throw RenderError("video encoding failed: " + averror(r));
  m.drain(false);
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.drain(true);
  if (int r = av_write_trailer(m.fmt); r < 0) throw RenderError("cannot finish the video: " + averror(r));
  m.finished = true;
}

}  // namespace asmplan::render
