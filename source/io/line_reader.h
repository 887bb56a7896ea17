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
    /// Lines of a text file without comments, with their 1-based numbers.
    class LineReader
    {
    public:
      explicit LineReader(const std::string &path)
        : path(path)
        , in(path)
      {
        if (!in)
          throw InputError(path, 0, "cannot open the file");
      }

      /// The next line with content, or false at the end of the file.
      bool
      next(std::string &line)
      {
        while (std::getline(in, line))
          {
            ++number;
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
