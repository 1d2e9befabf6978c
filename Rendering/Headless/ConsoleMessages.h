/**
 * What proxyimages-render says on the console: its name, its exit codes, and its error, warning
 * and progress lines on stderr.
 */
#ifndef ProxyImages_ConsoleMessages_h
#define ProxyImages_ConsoleMessages_h

#include <string>

namespace proxyimages
{
namespace headless
{
extern const char* const Prog;

// Exit codes: 1 a run-time failure (bundle, EGL, rendering, writing), 2 a bad command line.
constexpr int ExitFailure = 1;
constexpr int ExitUsage = 2;

/// Prints "proxyimages-render: error: message" and returns `code`.
int Fail(const std::string& message, int code = ExitFailure);

/// Prints "proxyimages-render: warning: message" unless `quiet`.
void Warn(bool quiet, const std::string& message);

/// Prints "[proxyimages-render] message" (progress, information) unless `quiet`.
void Info(bool quiet, const std::string& message);
} // namespace headless
} // namespace proxyimages

#endif
