/**
 * @file
 * Line-oriented reading of text mesh formats: comments stripped, 1-based
 * line numbers for every error.  Private to the library.
 */
#pragma once

#include <intact/base/types.h>
#include <intact/io/input_error.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace intact::internal
{
    /// The longest line the text readers take (1 MiB): far above any line
    /// of a surface file but for a polygon of over 100,000 vertices.
    inline constexpr std::size_t max_line_length = std::size_t(1) << 20;

    /**
     * std::getline() that stops at max_line_length characters: a file of
     * one endless line (or /dev/zero) must not be read whole into memory.
     * Throws InputError naming @p path and line @p number when a line is
     * longer.
     */
    inline bool
    read_bounded_line(std::istream &in, std::string &line, const std::string &path, const std::size_t number)
    {
      line.clear();
      std::streambuf *buffer = in.rdbuf();
      if (!in || buffer == nullptr)
        return false;
      for (;;)
        {
          const int c = buffer->sbumpc();
          if (c == std::char_traits<char>::eof())
            {
              in.setstate(std::ios::eofbit);
              return !line.empty();
            }
          if (c == '\n')
            return true;
          if (line.size() >= max_line_length)
            throw InputError(path, number,
                             "line longer than " + std::to_string(max_line_length) +
                               " characters: not a surface mesh file, or a polygon of more vertices than intact "
                               "reads");
          line.push_back(static_cast<char>(c));
        }
    }

    /// Lines of a text file without comments, with their 1-based numbers.
    class LineReader
    {
    public:
      explicit LineReader(const std::string &path)
        : path(path)
      {
        require_regular_file(path);
        in.open(path, std::ios::binary);
        if (!in)
          throw FileAccessError(path, "cannot open the file");
      }



      /// The next line with content, or false at the end of the file; a
      /// line longer than max_line_length is an error.
      bool
      next(std::string &line)
      {
        while (read_bounded_line(in, line, path, number + 1))
          {
            ++number;
            if (number == 1 && line.starts_with("\xEF\xBB\xBF")) // a UTF-8 byte-order mark
              line.erase(0, 3);
            if (const auto hash = line.find('#'); hash != std::string::npos)
              line.erase(hash);
            if (line.find_first_not_of(" \t\r") != std::string::npos)
              return true;
          }
        return false;
      }

      void
      require(std::string &line, const std::string &what)
      {
        if (!next(line))
          fail("the file ends before " + what);
      }

      /// require() with the description made only if the file ends: the
      /// readers call it for every vertex and facet.
      template <typename Describe>
      void
      require_lazily(std::string &line, const Describe &what)
      {
        if (!next(line))
          fail("the file ends before " + what());
      }

      [[noreturn]] void
      fail(const std::string &problem) const
      {
        throw InputError(path, number, problem);
      }

      const std::string path;
      std::size_t number = 0;

    private:
      std::ifstream in;
    };

    /**
     * At most @p n characters of @p text for a message, with what is not
     * printable ASCII shown as \xNN: an error message must never echo a
     * whole line of a hostile file, nor invisible bytes.
     */
    inline std::string
    quoted(const std::string_view text, const std::size_t n = 40)
    {
      static const char digits[] = "0123456789abcdef";
      std::string s = "'";
      for (std::size_t i = 0; i < text.size() && i < n; ++i)
        {
          const auto c = static_cast<unsigned char>(text[i]);
          if (c >= 0x20 && c < 0x7f && c != '\\')
            s.push_back(static_cast<char>(c));
          else
            s.append("\\x").push_back(digits[c >> 4]), s.push_back(digits[c & 15]);
        }
      if (text.size() > n)
        s.append("...");
      return s.append("'");
    }

    /**
     * The whitespace-separated fields of one line, read in place: an
     * istringstream per line, and a string per field, were most of the
     * time of reading a large OFF file (hammer.obj: 2.5 MB).  Fields are
     * split at the characters operator>> skips (std::isspace in the C
     * locale), so both parse the same numbers.
     */
    class Fields
    {
    public:
      explicit Fields(const std::string &line)
        : rest(line)
      {}

      /// The next field, or an empty view at the end of the line.
      std::string_view
      next()
      {
        const auto space = [](const char c) {
          return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
        };
        std::size_t i = 0;
        while (i < rest.size() && space(rest[i]))
          ++i;
        std::size_t j = i;
        while (j < rest.size() && !space(rest[j]))
          ++j;
        const std::string_view field = rest.substr(i, j - i);
        rest.remove_prefix(j);
        return field;
      }

    private:
      std::string_view rest;
    };

    /// The next field of @p s as a number, if it is one in whole.
    template <typename T>
    bool
    parse(Fields &s, T &value)
    {
      const std::string_view token = s.next();
      if (token.empty())
        return false;
      const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
      return error == std::errc() && end == token.data() + token.size();
    }

    /// Reads whitespace-separated numbers of one line.
    template <typename T>
    bool
    parse(std::istringstream &s, T &value)
    {
      std::string token;
      if (!(s >> token))
        return false;
      const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
      return error == std::errc() && end == token.data() + token.size();
    }

  /**
   * The @p k corner indices of facet @p f, read from @p in: each shifted
   * by -@p first (0- or 1-based files) and checked to name one of the
   * @p n points, an error naming the facet and the index otherwise.
   */
  template <typename Stream>
  std::vector<VertexId>
  read_polygon(const LineReader &reader, Stream &in, const long long f, const long long k, const long long first,
               const long long n, const std::string &noun)
  {
    std::vector<VertexId> polygon;
    for (long long j = 0; j < k; ++j)
      {
        long long index = -1;
        if (!parse(in, index))
          reader.fail("facet " + std::to_string(f) + ": expected " + std::to_string(k) + " " + noun + " indices");
        if (index - first < 0 || index - first >= n)
          reader.fail("facet " + std::to_string(f) + " names " + noun + " " + std::to_string(index) + ", outside " +
                      std::to_string(first) + ".." + std::to_string(first + n - 1));
        polygon.push_back(static_cast<VertexId>(index - first));
      }
    return polygon;
  }
} // namespace intact::internal
