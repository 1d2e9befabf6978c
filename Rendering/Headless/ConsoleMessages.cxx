#include "ConsoleMessages.h"

#include <iostream>

namespace proxyimages
{
namespace headless
{
const char* const Prog = "proxyimages-render";

int Fail(const std::string& message, int code)
{
  std::cerr << Prog << ": error: " << message << std::endl;
  return code;
}

void Warn(bool quiet, const std::string& message)
{
  if (!quiet)
  {
    std::cerr << Prog << ": warning: " << message << std::endl;
  }
}

void Info(bool quiet, const std::string& message)
{
  if (!quiet)
  {
    std::cerr << "[" << Prog << "] " << message << std::endl;
  }
}
} // namespace headless
} // namespace proxyimages
