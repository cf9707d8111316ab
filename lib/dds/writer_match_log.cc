#include "dds/writer_match_log.h"

#include <spdlog/spdlog.h>

namespace roadcast::dds {

void WriterMatchLog::on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                                            const eprosima::fastdds::dds::PublicationMatchedStatus& s) {
  spdlog::info("{}: a reader {}, {} matched now", topic_, s.current_count_change > 0 ? "matched" : "left", s.current_count);
}

}  // namespace roadcast::dds
