#include <intact/io/write_atomically.h>
#include <intact/io/write_quality_plot.h>

#include <algorithm>
#include <cmath>
#include <ostream>

namespace intact
{
  namespace
  {
    constexpr double width = 760, height = 420, left = 70, right = 20, top = 50, bottom = 60;

    std::string
    escape(const std::string &text)
    {
      std::string out;
      for (const char c : text)
        out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
      return out;
    }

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

    void
    axes(std::ostream &o, const double y_max, const std::string &title)
    {
      const double w = width - left - right, h = height - top - bottom;
      o << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">" << escape(title)
        << "</text>\n";
      o << "<line x1=\"" << left << "\" y1=\"" << top + h << "\" x2=\"" << left + w << "\" y2=\"" << top + h
        << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\""
        << top + h << "\" stroke=\"black\"/>\n";
      for (int a = 0; a <= 180; a += 30)
        o << "<text x=\"" << left + w * a / 180 << "\" y=\"" << top + h + 18 << "\" text-anchor=\"middle\">" << a
          << "</text>\n";
      o << "<text x=\"" << left + w / 2 << "\" y=\"" << height - 18
        << "\" text-anchor=\"middle\">dihedral angle (degrees)</text>\n";
      for (int k = 0; k <= 4; ++k)
        o << "<text x=\"" << left - 6 << "\" y=\"" << top + h - h * k / 4 + 4 << "\" text-anchor=\"end\">"
          << std::round(1000 * y_max * k / 4) / 10 << "%</text>\n";
    }

    void
    bars(std::ostream &o, const std::vector<double> &f, const double y_max, const bool filled)
    {
      const double w = width - left - right, h = height - top - bottom, bin = w / 180;
      if (filled)
        {
          for (std::size_t k = 0; k < f.size(); ++k)
            if (f[k] > 0)
              o << "<rect x=\"" << left + bin * k << "\" y=\"" << top + h - h * f[k] / y_max << "\" width=\"" << bin
                << "\" height=\"" << h * f[k] / y_max << "\" fill=\"#3b75af\"/>\n";
          return;
        }
      o << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\" points=\"";
      for (std::size_t k = 0; k < f.size(); ++k)
        o << left + bin * k << ',' << top + h - h * f[k] / y_max << ' ' << left + bin * (k + 1) << ','
          << top + h - h * f[k] / y_max << ' ';
      o << "\"/>\n";
    }

    void
    legend(std::ostream &o, const int line, const QualityStatistics &q, const std::string &name, const char *colour)
    {
      o << "<text x=\"" << width - right - 10 << "\" y=\"" << top + 16 * line << "\" text-anchor=\"end\" fill=\""
        << colour << "\">" << escape(name) << ": min " << q.dihedral_min << "&#176;, max " << q.dihedral_max
        << "&#176;, " << q.sharp_angle_histogram.back() << " angles below 3&#176; (" << q.tets
        << " tets)</text>\n";
    }

    void
    plot(const std::string &path, const QualityStatistics *q[2], const std::string *names[2],
         const std::string &title)
    {
      write_atomically(path, [&](std::ostream &o) {
        o.precision(4);
        const std::vector<double> f0 = fractions(*q[0]), f1 = q[1] ? fractions(*q[1]) : std::vector<double>{};
        double y_max = 1e-3;
        for (const auto *f : {&f0, &f1})
          for (const double x : *f)
            y_max = std::max(y_max, x);
        y_max = std::ceil(y_max * 100) / 100;
        o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
          << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        axes(o, y_max, title);
        bars(o, f0, y_max, true);
        legend(o, 1, *q[0], *names[0], "#3b75af");
        if (q[1])
          {
            bars(o, f1, y_max, false);
            legend(o, 2, *q[1], *names[1], "#d62728");
          }
        o << "</svg>\n";
      });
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
