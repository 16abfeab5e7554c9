#include "drivers/gps/gps_cycle.h"

namespace navd::drv::gps {

CycleTracker::Begin CycleTracker::begin(bool timed, std::int64_t tag, int type) {
  Begin r = Begin::Merge;
  if (timed && has_tag_ && tag != tag_) {
    r = closed_ ? Begin::New : Begin::CloseAndNew;
    if (!closed_ || ender_ < 0) ender_ = last_type_;
    tag_ = tag;
    closed_ = false;
  } else if (closed_ && timed) {
    ender_ = -1;  // relearned at the next change of tag
    r = Begin::Ignore;
  } else if (closed_) {
    closed_ = false;
    has_tag_ = false;
    r = Begin::New;
  } else if (timed && !has_tag_) {
    has_tag_ = true;
    tag_ = tag;
  }
  last_type_ = type;
  return r;
}

bool CycleTracker::complete(int type) {
  if (closed_ || !has_tag_ || type != ender_) return false;
  closed_ = true;
  return true;
}

}  // namespace navd::drv::gps
