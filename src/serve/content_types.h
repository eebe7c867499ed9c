// The content types the server answers with.
//
// cpp-httplib 0.11 compresses an answer itself whenever the browser accepts it (every browser
// does) and its type is text/*, or exactly application/json, application/javascript or
// image/svg+xml: with brotli at quality 11, about 1 MB/s here. The 221 MB view of a scan of
// 1.3M triangles took 263 s to start arriving, three.min.js 1 s on every page load. The server
// listens on loopback unless told otherwise, where compression saves nothing, so the answers that
// can be large carry a charset parameter, which keeps them out of that list. The page's HTML and
// CSS, a few KB, stay text/*.
#pragma once

namespace holdfast::serve {

inline constexpr const char* kJsonType = "application/json; charset=utf-8";
inline constexpr const char* kJavaScriptType = "application/javascript; charset=utf-8";
inline constexpr const char* kSvgType = "image/svg+xml; charset=utf-8";

}  // namespace holdfast::serve
