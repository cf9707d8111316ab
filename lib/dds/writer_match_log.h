// A writer's listener that logs each reader matching it or leaving it, with how many are matched
// then. A volatile sample reaches only the readers its writer has matched when it is written, and
// the writer may match a reader after that reader has discovered it: this log is where an operator
// sees who subscribes, and what a test waits for before it sends what must be recorded.
#pragma once

#include <string>

#include <fastdds/dds/publisher/DataWriterListener.hpp>

namespace roadcast::dds {

class WriterMatchLog : public eprosima::fastdds::dds::DataWriterListener {
 public:
  explicit WriterMatchLog(std::string topic) : topic_(std::move(topic)) {}
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*, const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;

 private:
  std::string topic_;  // the native name (rc/...), whatever the wire's naming
};

}  // namespace roadcast::dds
