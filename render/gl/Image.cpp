#include "render/gl/Image.hpp"

#include <algorithm>
#include <utility>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "core/support/AtomicFile.hpp"
#include "core/support/InputError.hpp"

namespace asmplan::render {

namespace {
void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

std::string encodePng(const Image& image) {
  std::string out;
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("encodePng: empty image");
  if (!stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw std::runtime_error("encodePng: the PNG encoder failed");
  return out;
}

void writePng(const Image& image, const std::string& path) {
  const std::string bytes = encodePng(image);
  writeFileAtomically(path, [&](std::ostream& os) { os.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw InputError(path, "", std::string("cannot read the image: ") + stbi_failure_reason());
  Image img(w, h);
  std::copy(data, data + img.rgba.size(), img.rgba.begin());
  stbi_image_free(data);
  return img;
}

Image downsample(const Image& image, int factor) {
  if (factor <= 1) return image;
  Image out(image.width / factor, image.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx) {
          const std::uint8_t* p = image.at(x * factor + dx, y * factor + dy);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      std::uint8_t* q = out.at(x, y);
      for (int c = 0; c < 4; ++c) q[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  return out;
}

Image downsampleGlRows(const std::uint8_t* rgba, int width, int height, int factor, Image reuse) {
  factor = std::max(factor, 1);
  Image out = std::move(reuse);  // every byte is written below
  out.width = width / factor;
  out.height = height / factor;
  out.rgba.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4);
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  const unsigned n = static_cast<unsigned>(factor * factor), half = n / 2;
  for (int y = 0; y < out.height; ++y) {
    // Output row y comes from the factor GL rows counted from the top.
    const std::uint8_t* rows[4];
    for (int dy = 0; dy < factor && dy < 4; ++dy)
      rows[dy] = rgba + static_cast<std::size_t>(height - 1 - (y * factor + dy)) * stride;
    std::uint8_t* q = out.rgba.data() + static_cast<std::size_t>(y) * out.width * 4;
    if (factor == 1) {
      std::copy(rows[0], rows[0] + stride, q);
      for (int x = 0; x < out.width; ++x) q[4 * x + 3] = 255;
      continue;
    }
    int x = 0;
#ifdef __SSE2__
    if (factor == 2) {  // four source pixels of two rows (two output pixels) at a time, exact sums
      const __m128i zero = _mm_setzero_si128(), two = _mm_set1_epi16(2), opaque = _mm_set1_epi32(static_cast<int>(0xFF000000u));
      for (; x + 2 <= out.width; x += 2, q += 8) {
        const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[0] + static_cast<std::size_t>(x) * 8));
        const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[1] + static_cast<std::size_t>(x) * 8));
        // Per output pixel: its 2 x 2 block summed in 16 bits.
        const __m128i lo = _mm_add_epi16(_mm_unpacklo_epi8(a, zero), _mm_unpacklo_epi8(b, zero));  // pixels 0, 1
        const __m128i hi = _mm_add_epi16(_mm_unpackhi_epi8(a, zero), _mm_unpackhi_epi8(b, zero));  // pixels 2, 3
        const __m128i s0 = _mm_add_epi16(lo, _mm_srli_si128(lo, 8)), s1 = _mm_add_epi16(hi, _mm_srli_si128(hi, 8));
        const __m128i sums = _mm_unpacklo_epi64(s0, s1);
        const __m128i avg = _mm_srli_epi16(_mm_add_epi16(sums, two), 2);
        const __m128i packed = _mm_or_si128(_mm_packus_epi16(avg, zero), opaque);
        _mm_storel_epi64(reinterpret_cast<__m128i*>(q), packed);
      }
    }
#endif
    for (; x < out.width; ++x, q += 4) {
      unsigned sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* p = rows[dy] + static_cast<std::size_t>(x) * factor * 4;
        for (int dx = 0; dx < factor; ++dx, p += 4) sum[0] += p[0], sum[1] += p[1], sum[2] += p[2];
      }
      q[0] = static_cast<std::uint8_t>((sum[0] + half) / n);
      q[1] = static_cast<std::uint8_t>((sum[1] + half) / n);
      q[2] = static_cast<std::uint8_t>((sum[2] + half) / n);
      q[3] = 255;
    }
  }
  return out;
}

}  // namespace asmplan::render
