//! Jobs of an experiment: scheduled longest-expected first over all cores, and shardable over
//! many machines (docs/scale-out.md).
//!
//! An experiment's work is a sequence of *batches* of independent jobs (a batch: the runs of
//! one `par_runs`-like call, named by the caller). Job `j` of every batch belongs to shard
//! `j mod N`: a fixed assignment that depends only on the job's index, never on the machine,
//! the thread count or the timing. With `--shard K/N` an experiment computes only its own
//! jobs and records their results ([`Partial`]); `experiment merge` re-runs the experiment
//! with every job's result taken from the partials instead of computed, so its report is
//! made by exactly the code, from exactly the values, of the unsharded run.
//!
//! Results are kept as YAML values: f64 is written in its shortest round-trip form (and
//! infinities and NaN have spellings), so every value reads back bit for bit.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::str::FromStr;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Shard `index` of `count` (0 ≤ index < count).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Whether job `j` of a batch is this shard's.
    pub fn owns(&self, j: usize) -> bool {
        j % self.count == self.index
    }
}

impl FromStr for Shard {
    type Err = String;
    /// `K/N` with 0 ≤ K < N (Slurm's `SLURM_ARRAY_TASK_ID` and Kubernetes'
    /// `JOB_COMPLETION_INDEX` count from 0).
    fn from_str(s: &str) -> Result<Shard, String> {
        let bad = || format!("`{s}`: expected K/N with 0 <= K < N, e.g. 0/4");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = k.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

/// How an experiment's jobs are computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Mode {
    /// Every job, here (the ordinary run).
    #[default]
    All,
    /// Only this shard's jobs, recording their results.
    Shard(Shard),
    /// Every job's result from the recorded ones (merging partials).
    Replay,
}

/// The jobs' mode and their recorded results, shared by every batch of one experiment.
#[derive(Debug, Default)]
pub struct Jobs {
    mode: Mode,
    results: Mutex<BTreeMap<String, serde_yaml::Value>>,
    /// Replay: keys that were asked for and not recorded (computed instead), and keys used.
    missing: Mutex<Vec<String>>,
    used: AtomicUsize,
    /// A result that could not be written or read back.
    error: Mutex<Option<String>>,
}

impl Jobs {
    /// Computes everything here.
    pub fn all() -> Jobs {
        Jobs::default()
    }

    /// Computes shard `s`'s jobs and records them.
    pub fn shard(s: Shard) -> Jobs {
        Jobs {
            mode: Mode::Shard(s),
            ..Jobs::default()
        }
    }

    /// Takes every job's result from `results` (the union of all shards' partials).
    pub fn replay(results: BTreeMap<String, serde_yaml::Value>) -> Jobs {
        Jobs {
            mode: Mode::Replay,
            results: Mutex::new(results),
            ..Jobs::default()
        }
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The recorded results (what a shard writes).
    pub fn results(&self) -> BTreeMap<String, serde_yaml::Value> {
        lock(&self.results).clone()
    }

    /// After a shard or a replay: why its results cannot be trusted, if they cannot. A replay
    /// must use every recorded result and find every one it asks for.
    pub fn check(&self) -> Result<(), String> {
        if let Some(e) = lock(&self.error).clone() {
            return Err(e);
        }
        if self.mode == Mode::Replay {
            let missing = lock(&self.missing);
            if let Some(k) = missing.first() {
                return Err(format!(
                    "{} job(s) missing from the partial results (first: {k}); were all shards \
                     run with the same arguments and binary?",
                    missing.len()
                ));
            }
            let n = lock(&self.results).len();
            let used = self.used.load(Ordering::Relaxed);
            if used != n {
                return Err(format!(
                    "the partial results hold {n} jobs but the experiment used {used}; were \
                     they made with the same arguments?"
                ));
            }
        }
        Ok(())
    }

    fn fail(&self, e: String) {
        lock(&self.error).get_or_insert(e);
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Runs job `f(j)` for j in 0..n of batch `batch` as `jobs` says, longest `cost` first, and
/// returns the results in job order (the same whatever the mode, thread count or order).
///
/// In shard mode the jobs of other shards are not computed: their places hold a copy of one
/// of this shard's results (or of job 0's when it has none in this batch), so that the
/// experiment can go on to its next batches; its report is then meaningless and not written.
pub fn run_jobs<T>(
    jobs: &Jobs,
    batch: &str,
    n: usize,
    cost: &(dyn Fn(usize) -> f64 + Sync),
    f: &(dyn Fn(usize) -> T + Sync),
) -> Vec<T>
where
    T: Send + Clone + Serialize + DeserializeOwned,
{
    let key = |j: usize| format!("{batch}/{j}");
    match jobs.mode {
        Mode::All => schedule(&(0..n).collect::<Vec<_>>(), cost, f),
        Mode::Shard(s) => {
            let own: Vec<usize> = (0..n).filter(|j| s.owns(*j)).collect();
            let done = schedule(&own, cost, f);
            {
                let mut rec = lock(&jobs.results);
                for (j, r) in own.iter().zip(&done) {
                    match serde_yaml::to_value(r) {
                        Ok(v) => {
                            if rec.insert(key(*j), v).is_some() {
                                jobs.fail(format!("job {} computed twice", key(*j)));
                            }
                        }
                        Err(e) => jobs.fail(format!("recording job {}: {e}", key(*j))),
                    }
                }
            }
            let filler = match done.first() {
                Some(r) => r.clone(),
                None if n > 0 => f(0),
                None => return Vec::new(),
            };
            let mut done = done.into_iter();
            (0..n)
                .map(|j| match s.owns(j).then(|| done.next()).flatten() {
                    Some(r) => r,
                    None => filler.clone(),
                })
                .collect()
        }
        Mode::Replay => {
            let found: Vec<Option<T>> = {
                let rec = lock(&jobs.results);
                (0..n)
                    .map(|j| {
                        let v = rec.get(&key(j))?;
                        match serde_yaml::from_value(v.clone()) {
                            Ok(t) => Some(t),
                            Err(e) => {
                                jobs.fail(format!("reading job {}: {e}", key(j)));
                                None
                            }
                        }
                    })
                    .collect()
            };
            let absent: Vec<usize> = (0..n).filter(|j| found[*j].is_none()).collect();
            jobs.used.fetch_add(n - absent.len(), Ordering::Relaxed);
            lock(&jobs.missing).extend(absent.iter().map(|j| key(*j)));
            // A missing job is computed (so the values stay right), and reported by `check`.
            let mut computed = schedule(&absent, cost, f).into_iter();
            found
                .into_iter()
                .map(|r| match r {
                    Some(t) => t,
                    None => computed.next().unwrap_or_else(|| f(0)),
                })
                .collect()
        }
    }
}

/// Runs `f(j)` for every j of `js` over rayon's threads, each thread taking the next job in
/// order of decreasing `cost` (ties in index order) as it becomes free, so that the long
/// jobs start first and no thread idles while jobs remain. Returns the results in `js` order.
pub fn schedule<T: Send>(
    js: &[usize],
    cost: &(dyn Fn(usize) -> f64 + Sync),
    f: &(dyn Fn(usize) -> T + Sync),
) -> Vec<T> {
    let mut order: Vec<usize> = (0..js.len()).collect();
    order.sort_by(|a, b| cost(js[*b]).total_cmp(&cost(js[*a])));
    let slots: Vec<Mutex<Option<T>>> = js.iter().map(|_| Mutex::new(None)).collect();
    let next = AtomicUsize::new(0);
    let work = || {
        loop {
            let k = next.fetch_add(1, Ordering::Relaxed);
            let Some(&i) = order.get(k) else { break };
            let r = f(js[i]);
            *lock(&slots[i]) = Some(r);
        }
    };
    let threads = rayon::current_num_threads().clamp(1, js.len().max(1));
    rayon::scope(|s| {
        for _ in 1..threads {
            s.spawn(|_| work());
        }
        work();
    });
    slots
        .into_iter()
        .map(|m| {
            m.into_inner()
                .unwrap_or_else(|p| p.into_inner())
                .unwrap_or_else(|| unreachable!("every job index is taken exactly once"))
        })
        .collect()
}

/// What a shard writes: its jobs' results and what they were computed from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Partial {
    /// `reflex-nav-partial/1`.
    pub format: String,
    /// The binary's version: merge refuses partials of another.
    pub version: String,
    pub experiment: String,
    pub shard: Shard,
    /// The experiment's arguments, as given (merge re-runs with them).
    pub args: BTreeMap<String, String>,
    /// FNV-1a of the loaded inputs (constants, workspace, settings, model): merge checks that
    /// it loads the same ones.
    pub inputs: String,
    pub results: BTreeMap<String, serde_yaml::Value>,
}

/// The format tag of [`Partial`].
pub const PARTIAL_FORMAT: &str = "reflex-nav-partial/1";

impl Partial {
    /// The file name of shard `s` of `experiment`.
    pub fn file_name(experiment: &str, s: Shard) -> String {
        format!("{experiment}.shard-{}-of-{}.yaml", s.index, s.count)
    }
}

/// 64-bit FNV-1a of `text`, in hex: a fingerprint stable across builds and platforms.
pub fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// Checks that `parts` are all the shards of one sharded run, each once, and returns the
/// union of their results.
pub fn combine(parts: &[Partial]) -> Result<BTreeMap<String, serde_yaml::Value>, String> {
    let first = parts.first().ok_or("no partial results given")?;
    let n = first.shard.count;
    let mut seen = vec![false; n];
    let mut all = BTreeMap::new();
    for p in parts {
        if p.format != PARTIAL_FORMAT {
            return Err(format!("unknown partial format `{}`", p.format));
        }
        let same = p.version == first.version
            && p.experiment == first.experiment
            && p.args == first.args
            && p.inputs == first.inputs
            && p.shard.count == n;
        if !same {
            return Err(format!(
                "shard {}/{} of {} does not belong with shard {}/{} of {} (experiment, \
                 arguments, inputs, shard count and version must agree)",
                p.shard.index, p.shard.count, p.experiment, first.shard.index, n, first.experiment
            ));
        }
        match seen.get_mut(p.shard.index) {
            Some(s) if !*s => *s = true,
            _ => return Err(format!("shard {}/{n} given twice", p.shard.index)),
        }
        for (k, v) in &p.results {
            if all.insert(k.clone(), v.clone()).is_some() {
                return Err(format!("job {k} is in two partials"));
            }
        }
    }
    if let Some(k) = seen.iter().position(|s| !s) {
        return Err(format!("shard {k}/{n} is missing"));
    }
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_parses_and_owns_every_job_once() {
        assert!("3/3".parse::<Shard>().is_err());
        assert!("1/0".parse::<Shard>().is_err());
        assert!("x".parse::<Shard>().is_err());
        let shards: Vec<Shard> = (0..3).map(|k| format!("{k}/3").parse().unwrap()).collect();
        for j in 0..10 {
            assert_eq!(shards.iter().filter(|s| s.owns(j)).count(), 1);
        }
        assert!(shards[1].owns(4) && !shards[1].owns(5));
    }

    #[test]
    fn schedule_returns_results_in_job_order_whatever_the_costs() {
        let js: Vec<usize> = (0..50).collect();
        let r = schedule(&js, &|j| ((j * 37) % 11) as f64, &|j| j * j);
        assert_eq!(r, js.iter().map(|j| j * j).collect::<Vec<_>>());
    }

    #[test]
    fn shards_replayed_equal_the_whole_and_floats_survive() {
        let f = |j: usize| {
            (
                j as f64 / 3.0,
                if j == 2 {
                    f64::INFINITY
                } else {
                    0.1 * j as f64
                },
            )
        };
        let whole = run_jobs(&Jobs::all(), "b", 7, &|_| 0.0, &f);
        let mut union = BTreeMap::new();
        for k in 0..3 {
            let jobs = Jobs::shard(Shard { index: k, count: 3 });
            run_jobs(&jobs, "b", 7, &|_| 0.0, &f);
            jobs.check().unwrap();
            union.extend(jobs.results());
        }
        let replay = Jobs::replay(union);
        let merged = run_jobs(&replay, "b", 7, &|_| 0.0, &|_| (0.0f64, 0.0f64));
        replay.check().unwrap();
        assert_eq!(
            merged
                .iter()
                .map(|(a, b)| (a.to_bits(), b.to_bits()))
                .collect::<Vec<_>>(),
            whole
                .iter()
                .map(|(a, b)| (a.to_bits(), b.to_bits()))
                .collect::<Vec<_>>()
        );
        // A replay that lacks a job computes it but says so.
        let mut part = BTreeMap::new();
        let jobs = Jobs::shard(Shard { index: 0, count: 2 });
        run_jobs(&jobs, "b", 7, &|_| 0.0, &f);
        part.extend(jobs.results());
        let replay = Jobs::replay(part);
        assert_eq!(run_jobs(&replay, "b", 7, &|_| 0.0, &f), whole);
        assert!(replay.check().is_err());
    }
}
