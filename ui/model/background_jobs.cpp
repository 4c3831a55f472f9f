#include "model/background_jobs.hpp"

namespace rrw::ui {

BackgroundJobs::~BackgroundJobs() {
  for (QThread* t : threads_) {
    t->wait();
    delete t;
  }
}

}  // namespace rrw::ui
