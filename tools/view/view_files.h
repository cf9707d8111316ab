// roadcast-view's page and channel schemas, embedded at build time (embed_view_files.cmake) so
// that the installed program needs no file beside it.
#pragma once

#include <string>

namespace roadcast::view_files {

// The text of a file of tools/view by its path there ("page/index.html"); throws
// std::out_of_range for a file not embedded.
const std::string& text(const std::string& path);

}  // namespace roadcast::view_files
