// The viewer page of a result (docs/viewer.md): the bundle built from viewer/ by scripts/setup
// (index.html, viewer.js, viewer.css) plus result-data.js, which holds the result document as a
// JavaScript string so that the page opens from file:// with no fetch. `hump view` writes these
// files into its folder; a report (report.hpp) writes them into its viewer/ subfolder and links
// each movement to viewer/index.html#movement=N.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hump {

/// Where the built bundle is: $HUMP_VIEWER_DIST when set and not empty, else viewer/dist of the
/// data folder (io/data_paths.hpp); empty when no data folder is found. Throws InputError when
/// $HUMP_DATA_DIR is set to a folder that is not one.
std::string viewer_bundle_dir();

/// Whether `dir` holds a built bundle (index.html and viewer.js).
bool viewer_bundle_present(const std::string& dir);

/// The page's files as (path relative to the page's folder, content): every file of `bundle`,
/// byte for byte, and result-data.js with `result_json` (the document's text as given: the page
/// parses and checks it, so a damaged document gets a located message on the page) shown as
/// coming from `source` (a file name). Throws std::runtime_error that names scripts/setup when
/// `bundle` holds no built bundle (or, when it is empty, says where the data folder was looked
/// for), or naming a bundle file that cannot be read.
std::vector<std::pair<std::string, std::string>> viewer_page_files(
    const std::string& result_json, const std::string& source,
    const std::string& bundle = viewer_bundle_dir());

}  // namespace hump
