#pragma once
// A store's read as one committed state: inside a write transaction as it is, outside one in a read
// transaction of its own (begun, committed, or rolled back if the read throws). Internal to hp_store.

namespace hp {

template <class Begin, class Commit, class Rollback, class Read>
auto in_read_transaction(bool in_write, Begin begin, Commit commit, Rollback rollback, Read read) {
  if (in_write) return read();
  begin();
  try {
    auto out = read();
    commit();
    return out;
  } catch (...) {
    rollback();
    throw;
  }
}

}  // namespace hp
