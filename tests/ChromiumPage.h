#pragma once
// Loading a page in headless Chromium, for the tests of the study report:
// Chromium is driven through its DevTools protocol over a pipe
// (--remote-debugging-pipe: JSON messages separated by NUL, commands on the
// child's fd 3, answers and events on its fd 4), so no network port, no
// library and no script engine of our own are needed.
//
// What is checked while the page loads from disk: every request that failed
// (Network.loadingFailed), every console or log message of level error, every
// uncaught exception, and, after the load event, every <img> that did not
// decode (complete with a natural width of 0). A screenshot of the whole page
// is written as PNG.
//
// Chromium: $CLOGSIM_CHROMIUM, else `chromium` on PATH (Debian's package;
// .ci/install-deps.sh). It runs with a fresh profile in a temporary folder,
// --headless --no-sandbox (the tests may run as root) and every background
// service that would go to the network switched off.
#include <string>
#include <vector>

namespace clogsim::test {

struct PageCheck {
  std::string failure;                     ///< the driver could not do its job ("" = it did)
  std::vector<std::string> failedRequests; ///< "url: net::ERR_..."
  std::vector<std::string> errors;         ///< console errors, log errors, exceptions
  std::vector<std::string> brokenImages;   ///< src of images that did not decode
  int images = 0;                          ///< <img> elements on the page
  std::string title;                       ///< document.title
  int pageHeight = 0;                      ///< CSS pixels of the whole page
};

/// Loads `htmlFile` (a path on disk) at `width` CSS pixels and writes a
/// screenshot of the whole page to `screenshot`. Gives up after `timeoutSeconds`.
PageCheck loadInChromium(const std::string& htmlFile, const std::string& screenshot, int width = 1400,
                         double timeoutSeconds = 90.0);

}  // namespace clogsim::test
