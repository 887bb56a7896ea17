// The test models as the tests see it: tests/data, whose SOURCES.tsv lists
// each file with its origin, licence, checksum and whether it is a valid
// solid (valid_solid == yes), selected by file ending.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace intact::testing
{
  inline const std::string corpus = INTACT_CORPUS_DIR;

  /// Paths relative to the corpus of the models with one of @p endings,
  /// the valid solids only if @p valid_only.
  inline std::vector<std::string>
  corpus_models(const std::vector<std::string> &endings, const bool valid_only)
  {
    std::ifstream manifest(corpus + "/SOURCES.tsv");
    std::string line;
    std::getline(manifest, line); // header
    std::vector<std::string> models;
    while (std::getline(manifest, line))
      {
        std::vector<std::string> column;
        std::istringstream s(line);
        for (std::string c; std::getline(s, c, '\t');)
          column.push_back(c);
        if (column.size() <= 9 || (valid_only && column[9] != "yes"))
          continue;
        for (const std::string &e : endings)
          if (column[0].size() > e.size() && column[0].compare(column[0].size() - e.size(), e.size(), e) == 0)
            models.push_back(column[0]);
      }
    return models;
  }

  inline std::vector<std::string>
  valid_corpus_models(const std::vector<std::string> &endings)
  {
    return corpus_models(endings, true);
  }

  inline std::vector<std::string>
  corpus_models_with(const std::vector<std::string> &endings)
  {
    return corpus_models(endings, false);
  }
} // namespace intact::testing
