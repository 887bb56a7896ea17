/**
 * @file
 * The error of a reader: which file, which line, which element.
 */
#pragma once

#include <intact/base/exceptions.h>

#include <string>

namespace intact
{
  /// An input file that cannot be read as what it claims to be.
  class InputError : public Error
  {
  public:
    InputError(const std::string &file, std::size_t line, const std::string &problem);
    std::string file;
    /// 1-based line of the problem, 0 when the whole file is at fault.
    std::size_t line;
    std::string problem;
  };
} // namespace intact
