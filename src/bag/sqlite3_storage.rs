//! Reading rosbag2's `sqlite3` storage (`.db3`, the default of `ros2 bag record` up to
//! Humble): tables `topics(id, name, type, serialization_format[, offered_qos_profiles,
//! type_description_hash])`, `messages(id, topic_id, timestamp, data)`, and from Iron on
//! `message_definitions(topic_type, encoding, encoded_message_definition, ..)` with the
//! schemas. Messages come in row order (the order they were recorded), in batches.

use std::collections::{BTreeMap, VecDeque};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use rusqlite::{Connection, OpenFlags};

use super::bag_message::{BagMessage, Damage, OpenError, ReadTopic, intern};
use super::qos_profile;

/// A `messages` row: id, topic id, timestamp, data.
type Row = (i64, i64, i64, Vec<u8>);

/// Rows fetched per step.
const BATCH: i64 = 4096;

/// The 16-byte header of every SQLite 3 database.
const HEADER: &[u8; 16] = b"SQLite format 3\0";

pub(super) fn check_header(path: &Path) -> Result<(), OpenError> {
    let mut f = std::fs::File::open(path).map_err(|source| OpenError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut head = [0u8; 16];
    if f.read_exact(&mut head).is_ok() && head == *HEADER {
        Ok(())
    } else {
        Err(OpenError::NotSqlite {
            path: path.to_path_buf(),
        })
    }
}

/// Reading state of one `.db3` file.
pub(super) struct Sqlite3Scan {
    path: PathBuf,
    conn: Connection,
    topics: BTreeMap<i64, Arc<ReadTopic>>,
    last_row: i64,
    messages: u64,
}

impl Sqlite3Scan {
    pub(super) fn open(
        path: &Path,
        known: &mut Vec<Arc<ReadTopic>>,
    ) -> Result<Sqlite3Scan, Damage> {
        let damage = |what: String| Damage::whole_file(path, what);
        let mut head = [0u8; 16];
        let header_ok = std::fs::File::open(path)
            .and_then(|mut f| f.read_exact(&mut head))
            .map_err(|e| damage(format!("cannot open: {e}")))
            .map(|()| head == *HEADER)?;
        if !header_ok {
            return Err(damage("not a SQLite 3 database (bad header)".to_string()));
        }
        let flags = OpenFlags::SQLITE_OPEN_READ_ONLY | OpenFlags::SQLITE_OPEN_NO_MUTEX;
        let conn =
            Connection::open_with_flags(path, flags).map_err(|e| damage(format!("SQLite: {e}")))?;
        let sql = |e: rusqlite::Error| damage(format!("SQLite: {e}"));
        let tables: Vec<String> = conn
            .prepare("SELECT name FROM sqlite_master WHERE type = 'table'")
            .and_then(|mut st| st.query_map([], |r| r.get(0))?.collect())
            .map_err(sql)?;
        let has = |t: &str| tables.iter().any(|n| n == t);
        if !has("topics") || !has("messages") {
            return Err(damage(
                "not a rosbag2 database (no topics and messages tables)".to_string(),
            ));
        }
        let columns: Vec<String> = conn
            .prepare("SELECT name FROM pragma_table_info('topics')")
            .and_then(|mut st| st.query_map([], |r| r.get(0))?.collect())
            .map_err(sql)?;
        // type -> (encoding, definition), when the database carries them (Iron on).
        let mut definitions: BTreeMap<String, (String, String)> = BTreeMap::new();
        if has("message_definitions") {
            let rows: Vec<(String, String, String)> = conn
                .prepare(
                    "SELECT topic_type, encoding, encoded_message_definition \
                     FROM message_definitions ORDER BY id",
                )
                .and_then(|mut st| {
                    st.query_map([], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)))?
                        .collect()
                })
                .map_err(sql)?;
            for (t, enc, text) in rows {
                definitions.entry(t).or_insert((enc, text));
            }
        }
        let qos_column = if columns.iter().any(|c| c == "offered_qos_profiles") {
            "offered_qos_profiles"
        } else {
            "''"
        };
        let rows: Vec<(i64, String, String, String, String)> = conn
            .prepare(&format!(
                "SELECT id, name, type, serialization_format, {qos_column} FROM topics ORDER BY id"
            ))
            .and_then(|mut st| {
                st.query_map([], |r| {
                    Ok((r.get(0)?, r.get(1)?, r.get(2)?, r.get(3)?, r.get(4)?))
                })?
                .collect()
            })
            .map_err(sql)?;
        let mut topics = BTreeMap::new();
        for (id, name, type_name, format, qos) in rows {
            let (offered_qos, qos_error) = match qos_profile::parse_rosbag2_string(&qos) {
                Ok(q) => (q, None),
                Err(e) => (Vec::new(), Some(e.to_string())),
            };
            let (schema_encoding, schema_text) =
                definitions.get(&type_name).cloned().unwrap_or_default();
            let topic = ReadTopic {
                topic: name,
                type_name,
                schema_encoding,
                schema_text,
                message_encoding: format,
                offered_qos,
                qos_error,
            };
            topics.insert(id, intern(known, topic));
        }
        Ok(Sqlite3Scan {
            path: path.to_path_buf(),
            conn,
            topics,
            last_row: i64::MIN,
            messages: 0,
        })
    }

    fn damage(&self, what: String, skipped_rest: bool) -> Damage {
        Damage {
            file: self.path.clone(),
            offset: 0,
            record: u64::try_from(self.last_row).unwrap_or(0),
            what,
            messages_before: self.messages,
            skipped_rest,
        }
    }

    /// The next batch of rows, as far as they could be read, and the error that stopped it.
    fn fetch(&self) -> Result<(Vec<Row>, Option<rusqlite::Error>), rusqlite::Error> {
        let mut statement = self.conn.prepare_cached(
            "SELECT id, topic_id, timestamp, data FROM messages \
             WHERE id > ?1 ORDER BY id LIMIT ?2",
        )?;
        let rows = statement.query_map([self.last_row, BATCH], |r| {
            Ok((r.get(0)?, r.get(1)?, r.get(2)?, r.get(3)?))
        })?;
        let mut fetched = Vec::new();
        // Keep each row as it comes: a damaged page ends the batch, not what preceded it.
        for row in rows {
            match row {
                Ok(row) => fetched.push(row),
                Err(e) => return Ok((fetched, Some(e))),
            }
        }
        Ok((fetched, None))
    }

    /// Reads the next batch of rows. False at the end (or after damage).
    pub(super) fn step(&mut self, queue: &mut VecDeque<Result<BagMessage, Damage>>) -> bool {
        let (fetched, failure) = match self.fetch() {
            Ok(batch) => batch,
            Err(e) => {
                queue.push_back(Err(self.damage(format!("SQLite: {e}"), true)));
                return false;
            }
        };
        let got_any = !fetched.is_empty();
        for (id, topic_id, timestamp, data) in fetched {
            // `WHERE id > last ORDER BY id` on a corrupt table can hand back rows it already
            // gave: reading them again and again never ended and filled memory (found by
            // the `bag_sqlite` fuzz target). Row ids must grow.
            if id <= self.last_row {
                let what = format!(
                    "SQLite: row id {id} after row {} (corrupt table)",
                    self.last_row
                );
                queue.push_back(Err(self.damage(what, true)));
                return false;
            }
            self.last_row = id;
            let (Some(topic), Ok(time)) = (self.topics.get(&topic_id), u64::try_from(timestamp))
            else {
                let what = format!("message row {id}: unknown topic {topic_id} or negative time");
                queue.push_back(Err(self.damage(what, false)));
                continue;
            };
            queue.push_back(Ok(BagMessage {
                topic: topic.clone(),
                log_time: time,
                publish_time: time,
                sequence: 0,
                data,
            }));
            self.messages += 1;
        }
        if let Some(e) = failure {
            queue.push_back(Err(self.damage(format!("SQLite: {e}"), true)));
            return false;
        }
        if !got_any {
            return false;
        }
        true
    }
}
