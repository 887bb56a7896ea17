#include <intact/base/exceptions.h>
#include <intact/io/write_atomically.h>
#include <intact/io/write_quality_plot.h>

#include "io/png_image.h"
#include "io/raster_font.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace intact
{
  namespace
  {
    constexpr double width = 760, height = 420, left = 70, right = 20, top = 50, bottom = 60;
    const char *const degree = "\xB0"; // drawn as the degree sign by both canvases

    enum class Anchor
    {
      start,
      middle,
      end,
    };

    /// What the plot draws with; an SVG and a PNG canvas draw the same.
    class Canvas
    {
    public:
      virtual ~Canvas() = default;
      virtual void
      rect(double x, double y, double w, double h, const char *colour) = 0;
      virtual void
      line(double x1, double y1, double x2, double y2, const char *colour) = 0;
      virtual void
      text(double x, double y, const std::string &s, Anchor anchor, double size, const char *colour) = 0;
    };

    class SvgCanvas : public Canvas
    {
    public:
      explicit SvgCanvas(std::ostream &o)
        : o(o)
      {
        o.precision(4);
        o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
          << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
      }
      ~SvgCanvas() override
      {
        o << "</svg>\n";
      }
      void
      rect(double x, double y, double w, double h, const char *colour) override
      {
        o << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h << "\" fill=\"" << colour
          << "\"/>\n";
      }
      void
      line(double x1, double y1, double x2, double y2, const char *colour) override
      {
        o << "<line x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2 << "\" stroke=\""
          << colour << "\" stroke-width=\"1.5\"/>\n";
      }
      void
      text(double x, double y, const std::string &s, const Anchor anchor, const double size,
           const char *colour) override
      {
        o << "<text x=\"" << x << "\" y=\"" << y << "\" text-anchor=\""
          << (anchor == Anchor::start ? "start" : anchor == Anchor::middle ? "middle" : "end") << "\" font-size=\""
          << size << "\" fill=\"" << colour << "\">";
        for (const char c : s)
          o << (c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '\xB0' ? "&#176;" : std::string(1, c));
        o << "</text>\n";
      }

    private:
      std::ostream &o;
    };

    class PngCanvas : public Canvas
    {
    public:
      PngCanvas()
        : image(int(width), int(height))
      {}
      void
      rect(double x, double y, double w, double h, const char *colour) override
      {
        const auto c = rgb(colour);
        for (int j = int(std::lround(y)); j < int(std::lround(y + h)); ++j)
          for (int i = int(std::lround(x)); i < std::max(int(std::lround(x + w)), int(std::lround(x)) + 1); ++i)
            image.set(i, j, c);
      }
      void
      line(double x1, double y1, double x2, double y2, const char *colour) override
      {
        const auto c = rgb(colour);
        const int n = std::max(1, int(std::ceil(std::max(std::abs(x2 - x1), std::abs(y2 - y1)))));
        for (int k = 0; k <= n; ++k)
          image.set(int(std::lround(x1 + (x2 - x1) * k / n)), int(std::lround(y1 + (y2 - y1) * k / n)), c);
      }
      void
      text(double x, double y, const std::string &s, const Anchor anchor, const double size,
           const char *colour) override
      {
        const int scale = size >= 16 ? 2 : 1;
        const double w = double(6 * scale) * double(s.size());
        double at = anchor == Anchor::start ? x : anchor == Anchor::middle ? x - w / 2 : x - w;
        const auto c = rgb(colour);
        for (const char ch : s)
          {
            const auto rows = internal::glyph(ch);
            for (int r = 0; r < 7; ++r)
              for (int b = 0; b < 5; ++b)
                if (rows[std::size_t(r)] & (0x10 >> b))
                  for (int dy = 0; dy < scale; ++dy)
                    for (int dx = 0; dx < scale; ++dx)
                      image.set(int(at) + b * scale + dx, int(y) - 7 * scale + r * scale + dy, c);
            at += 6 * scale;
          }
      }
      std::string
      encode() const
      {
        return image.encode();
      }

    private:
      static std::array<std::uint8_t, 3>
      rgb(const char *colour)
      {
        unsigned int r = 0, g = 0, b = 0;
        if (std::string(colour) == "black" || std::sscanf(colour, "#%2x%2x%2x", &r, &g, &b) != 3)
          return {0, 0, 0};
        return {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
      }
      internal::PngImage image;
    };

    /// Fractions of the angles per one-degree bin.
    std::vector<double>
    fractions(const QualityStatistics &q)
    {
      double total = 0;
      for (const std::size_t n : q.dihedral_histogram)
        total += static_cast<double>(n);
      std::vector<double> f(180, 0.0);
      for (std::size_t k = 0; k < f.size() && k < q.dihedral_histogram.size(); ++k)
        f[k] = total > 0 ? q.dihedral_histogram[k] / total : 0.0;
      return f;
    }

    std::string
    number(const double x)
    {
      std::ostringstream o;
      o.precision(4);
      o << x;
      return o.str();
    }

    void
    axes(Canvas &c, const double y_max, const std::string &title)
    {
      const double w = width - left - right, h = height - top - bottom;
      c.text(width / 2, 24, title, Anchor::middle, 16, "black");
      c.line(left, top + h, left + w, top + h, "black");
      c.line(left, top, left, top + h, "black");
      for (int a = 0; a <= 180; a += 30)
        c.text(left + w * a / 180, top + h + 18, std::to_string(a), Anchor::middle, 12, "black");
      c.text(left + w / 2, height - 18, "dihedral angle (degrees)", Anchor::middle, 12, "black");
      for (int k = 0; k <= 4; ++k)
        c.text(left - 6, top + h - h * k / 4 + 4, number(std::round(1000 * y_max * k / 4) / 10) + "%", Anchor::end,
               12, "black");
    }

    void
    bars(Canvas &c, const std::vector<double> &f, const double y_max, const bool filled)
    {
      const double w = width - left - right, h = height - top - bottom, bin = w / 180;
      for (std::size_t k = 0; k < f.size(); ++k)
        {
          const double y = top + h - h * f[k] / y_max;
          if (filled && f[k] > 0)
            c.rect(left + bin * double(k), y, bin, h * f[k] / y_max, "#3b75af");
          if (!filled)
            {
              c.line(left + bin * double(k), y, left + bin * double(k + 1), y, "#d62728");
              if (k + 1 < f.size())
                c.line(left + bin * double(k + 1), y, left + bin * double(k + 1), top + h - h * f[k + 1] / y_max,
                       "#d62728");
            }
        }
    }

    void
    legend(Canvas &c, const int line, const QualityStatistics &q, const std::string &name, const char *colour)
    {
      c.text(width - right - 10, top + 16 * line,
             name + ": min " + number(q.dihedral_min) + degree + ", max " + number(q.dihedral_max) + degree + ", " +
               std::to_string(q.sharp_angle_histogram.back()) + " angles below 3" + degree + " (" +
               std::to_string(q.tets) + " tets)",
             Anchor::end, 12, colour);
    }

    void
    draw(Canvas &c, const QualityStatistics *q[2], const std::string *names[2], const std::string &title)
    {
      const std::vector<double> f0 = fractions(*q[0]), f1 = q[1] ? fractions(*q[1]) : std::vector<double>{};
      double y_max = 1e-3;
      for (const auto *f : {&f0, &f1})
        for (const double x : *f)
          y_max = std::max(y_max, x);
      y_max = std::ceil(y_max * 100) / 100;
      axes(c, y_max, title);
      bars(c, f0, y_max, true);
      legend(c, 1, *q[0], *names[0], "#3b75af");
      if (q[1])
        {
          bars(c, f1, y_max, false);
          legend(c, 2, *q[1], *names[1], "#d62728");
        }
    }

    bool
    ends_with(const std::string &s, const std::string &e)
    {
      if (s.size() < e.size())
        return false;
      for (std::size_t i = 0; i < e.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - e.size() + i])) != e[i])
          return false;
      return true;
    }

    void
    plot(const std::string &path, const QualityStatistics *q[2], const std::string *names[2],
         const std::string &title)
    {
      if (ends_with(path, ".svg"))
        write_atomically(path, [&](std::ostream &o) {
          SvgCanvas c(o);
          draw(c, q, names, title);
        });
      else if (ends_with(path, ".png"))
        {
          PngCanvas c;
          draw(c, q, names, title);
          const std::string png = c.encode();
          write_atomically(path, [&](std::ostream &o) { o.write(png.data(), std::streamsize(png.size())); });
        }
      else
        throw Error("unknown plot format for '" + path + "': use .svg or .png");
    }
  } // namespace

  void
  write_quality_plot(const std::string &path, const QualityStatistics &quality, const std::string &title)
  {
    const QualityStatistics *q[2] = {&quality, nullptr};
    const std::string name = "intact";
    const std::string *names[2] = {&name, nullptr};
    plot(path, q, names, title);
  }

  void
  write_quality_plot(const std::string &path, const QualityStatistics &first, const std::string &first_name,
                     const QualityStatistics &second, const std::string &second_name, const std::string &title)
  {
    const QualityStatistics *q[2] = {&first, &second};
    const std::string *names[2] = {&first_name, &second_name};
    plot(path, q, names, title);
  }
} // namespace intact
