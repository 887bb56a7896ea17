// libFuzzer target for one surface reader (chosen by INTACT_FUZZ_EXTENSION
// at compile time): the bytes become a file of that format, which
// read_surface() must either read or reject with intact::Error, and which
// validate_surface() must then check without crashing.  Built and run by
// tests/fuzz/run_fuzzers.sh (clang, not in CI).
#include <intact/io/input_error.h>
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/validate_surface.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, const std::size_t size)
{
  static const std::string path = "/tmp/intact_fuzz_" + std::to_string(::getpid()) + INTACT_FUZZ_EXTENSION;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
  }
  try
    {
      intact::SurfaceMesh s = intact::read_surface(path);
      if (s.triangles.size() < 20000)
        intact::validate_surface(s);
    }
  catch (const intact::Error &)
    {
      // a clean rejection is the expected outcome for most inputs
    }
  return 0;
}
