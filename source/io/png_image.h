// An RGB raster and its PNG encoding, for the plots (io/write_quality_plot.cc):
// no library needed, the image data stored in uncompressed deflate blocks
// (a plot of 760 x 420 pixels is under 1 MB).  Private to the library.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace intact::internal
{
  class PngImage
  {
  public:
    PngImage(const int width, const int height)
      : width_(width)
      , height_(height)
      , rgb_(std::size_t(width) * std::size_t(height) * 3, 255)
    {}

    void
    set(const int x, const int y, const std::array<std::uint8_t, 3> &colour)
    {
      if (x < 0 || y < 0 || x >= width_ || y >= height_)
        return;
      const std::size_t i = (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3;
      rgb_[i] = colour[0], rgb_[i + 1] = colour[1], rgb_[i + 2] = colour[2];
    }

    /// The PNG file: signature, IHDR, one IDAT (zlib, stored blocks), IEND.
    std::string
    encode() const
    {
      std::string raw;
      raw.reserve(rgb_.size() + std::size_t(height_));
      for (int y = 0; y < height_; ++y)
        {
          raw.push_back('\0'); // filter: none
          raw.append(reinterpret_cast<const char *>(rgb_.data()) + std::size_t(y) * std::size_t(width_) * 3,
                     std::size_t(width_) * 3);
        }
      std::string z = "\x78\x01";
      for (std::size_t at = 0; at < raw.size() || at == 0;)
        {
          const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
          z.push_back(at + n == raw.size() ? '\x01' : '\x00');
          put16le(z, std::uint16_t(n));
          put16le(z, std::uint16_t(~n));
          z.append(raw, at, n);
          at += n;
          if (n == 0)
            break;
        }
      std::uint32_t a = 1, b = 0; // Adler-32 of the raw data
      for (const char c : raw)
        a = (a + static_cast<std::uint8_t>(c)) % 65521, b = (b + a) % 65521;
      put32be(z, (b << 16) | a);
      std::string png = "\x89PNG\r\n\x1a\n";
      std::string header;
      put32be(header, std::uint32_t(width_));
      put32be(header, std::uint32_t(height_));
      header.append("\x08\x02\x00\x00\x00", 5); // 8 bits, RGB, deflate, no filter choice, no interlace
      chunk(png, "IHDR", header);
      chunk(png, "IDAT", z);
      chunk(png, "IEND", "");
      return png;
    }

  private:
    static void
    put16le(std::string &s, const std::uint16_t x)
    {
      s.push_back(char(x & 0xff)), s.push_back(char(x >> 8));
    }

    static void
    put32be(std::string &s, const std::uint32_t x)
    {
      for (int k = 3; k >= 0; --k)
        s.push_back(char((x >> (8 * k)) & 0xff));
    }

    static std::uint32_t
    crc32(const std::string &data)
    {
      std::uint32_t c = 0xffffffffu;
      for (const char ch : data)
        {
          c ^= static_cast<std::uint8_t>(ch);
          for (int k = 0; k < 8; ++k)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        }
      return c ^ 0xffffffffu;
    }

    static void
    chunk(std::string &png, const char *type, const std::string &data)
    {
      put32be(png, std::uint32_t(data.size()));
      const std::string typed = std::string(type) + data;
      png += typed;
      put32be(png, crc32(typed));
    }

    int width_, height_;
    std::vector<std::uint8_t> rgb_;
  };
} // namespace intact::internal
