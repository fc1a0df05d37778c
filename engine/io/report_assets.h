// The report page's assets, embedded at build time by cmake/EmbedReportAssets.cmake from
// engine/io/report/ (page template, script, style) and its node_modules/ (uPlot, three.js,
// installed by tools/setup.sh). kHaveLibraries is false when the build found no libraries.
#pragma once

namespace sp::io::assets {
extern const bool kHaveLibraries;
extern const char* const kPageHtml;
extern const char* const kPageJs;
extern const char* const kPageCss;
extern const char* const kSweepJs;
extern const char* const kCommonJs;
extern const char* const kReplayJs;
extern const char* const kUplotJs;
extern const char* const kUplotCss;
extern const char* const kThreeJs;
}  // namespace sp::io::assets
