#include "cases/run/run_images.hpp"

#include "cases/pictures/run_pictures.hpp"

namespace rw {

std::size_t write_run_images(const std::filesystem::path& run_dir, const CaseConfig& c, std::vector<std::string>& notes) {
  const pictures::PicturesResult p = pictures::write_run_pictures(run_dir, c);
  notes.insert(notes.end(), p.notes.begin(), p.notes.end());
  return p.files.size();
}

}  // namespace rw
