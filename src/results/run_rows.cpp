#include "run_rows.hpp"

#include <algorithm>

#include "log_text.hpp"

namespace bench_mpi::detail {

namespace {

// Samples a progress INSERT takes at most (well below SQLite's limit of 32766 parameters).
constexpr std::size_t samplesPerInsert = 64;

// Each property's column (added if the table lacks it) after `keys`; the property names are
// recorded for the planner as `kind`.
std::vector<std::string> insertColumns(StoreTables& tables, const std::string& table,
                                       std::vector<std::string> keys, std::int64_t experimentId,
                                       std::int64_t plannerId, const std::string& kind,
                                       const PropertyList& properties) {
    for (std::size_t i = 0; i < properties.size(); ++i) {
        const auto& property = properties.columns()[i];
        keys.push_back(tables.column(table, property.column, property.type));
        tables.recordPlannerProperty(experimentId, plannerId, kind, properties.names()[i]);
    }
    return keys;
}

}  // namespace

RunRows::RunRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
                 const PropertyList& properties)
    : db_(tables.db()),
      experimentId_(experimentId),
      plannerId_(plannerId),
      insert_(
          tables.statement(insertSql("INSERT", "runs",
                                     insertColumns(tables, "runs", {"experimentid", "plannerid"},
                                                   experimentId, plannerId, "run", properties)))),
      rewritten_(properties.size()) {}

std::int64_t RunRows::insert(const std::vector<std::string_view>& values) {
    insert_.rewind().bind(1, experimentId_).bind(2, plannerId_);
    for (std::size_t i = 0; i < values.size(); ++i)
        insert_.bindView(static_cast<int>(i) + 3, storedRunValue(values[i], rewritten_[i]));
    insert_.run();
    return sqlite3_last_insert_rowid(db_);
}

ProgressRows::ProgressRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
                           const PropertyList& properties)
    : tables_(tables),
      columns_(insertColumns(tables, "progress", {"runid"}, experimentId, plannerId, "progress",
                             properties)),
      insertBySamples_(samplesPerInsert + 1, nullptr) {}

Statement& ProgressRows::insertOf(std::size_t samples) {
    if (!insertBySamples_[samples]) {
        // A repeated (runid, time) is skipped, as the script skips it: the primary key is the
        // only constraint of progress that OR IGNORE can meet. Rows of one VALUES list are
        // inserted in order, each on its own.
        std::string sql = insertSql("INSERT OR IGNORE", "progress", columns_);
        const auto row = sql.substr(sql.rfind(" ("));
        for (std::size_t i = 1; i < samples; ++i) sql += "," + row;
        insertBySamples_[samples] = &tables_.statement(sql);
    }
    return insertBySamples_[samples]->rewind();
}

void ProgressRows::insert(std::int64_t runId, std::size_t samples,
                          const std::vector<std::string_view>& values) {
    const std::size_t width = columns_.size() - 1;  // values per sample
    rewritten_.resize(samplesPerInsert * width);
    for (std::size_t first = 0; first < samples; first += samplesPerInsert) {
        const std::size_t count = std::min(samplesPerInsert, samples - first);
        auto& insert = insertOf(count);
        int parameter = 1;
        for (std::size_t sample = first; sample < first + count; ++sample) {
            insert.bind(parameter++, runId);
            for (std::size_t i = 0; i < width; ++i)
                insert.bindView(parameter++,
                                storedProgressValue(values[sample * width + i],
                                                    rewritten_[(sample - first) * width + i]));
        }
        insert.run();
    }
}

}  // namespace bench_mpi::detail
