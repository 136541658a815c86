// station/web_assets.hpp — the page and its libraries, compiled into the program.
//
// The table is generated at build time (cmake/embed_files.cmake) from web/ and from the uPlot
// package that the build fetched with `npm ci`, so the page needs no network at run time.
#ifndef BICOPTER_STATION_WEB_ASSETS_HPP
#define BICOPTER_STATION_WEB_ASSETS_HPP

#include <cstddef>

namespace bicopter::station {

struct WebAsset {
  const char* path;  ///< as requested, e.g. "/station.js"
  const char* content_type;
  const unsigned char* data;
  std::size_t size;
};

extern const WebAsset kWebAssets[];
extern const std::size_t kWebAssetCount;

}  // namespace bicopter::station

#endif  // BICOPTER_STATION_WEB_ASSETS_HPP
