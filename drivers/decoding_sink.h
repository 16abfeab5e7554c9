// A driver is a transport plus a decoder: this is the joint. Every record the
// transport reads goes first to the recorder (a navlog writer, when one is
// running, so that the recording holds exactly what was decoded), then to the
// decoder, whose samples go to `out`. The same decoder fed from a navlog
// file needs no transport at all.
#pragma once

#include "drivers/decoder.h"

namespace navd::drv {

class DecodingSink final : public RecordSink {
 public:
  DecodingSink(Decoder& decoder, SampleSink& out, RecordSink* recorder = nullptr)
      : decoder_(decoder), out_(out), recorder_(recorder) {}
  void record(const RawRecord& r) override {
    if (recorder_) recorder_->record(r);
    decoder_.feed(r, out_);
  }

 private:
  Decoder& decoder_;
  SampleSink& out_;
  RecordSink* recorder_;
};

}  // namespace navd::drv
