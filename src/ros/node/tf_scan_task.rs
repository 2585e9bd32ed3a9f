//! The DDS side of the node's TF, laser and map inputs: `/tf` (reliable, volatile, depth
//! 100), `/tf_static` (reliable, transient local, depth 100, so a late joiner still gets a
//! `static_transform_publisher`'s edges), `scan` (sensor-data QoS: best effort, depth 5),
//! `costmap` (nav_msgs/OccupancyGrid; reliable, transient local, depth 1, as Nav2's costmaps
//! and `map_server` publish), and what is built from them: the scan's circles on
//! `~/scan_obstacles`, its walls on `~/scan_segments`, both on `~/scan_markers`
//! (visualization_msgs/MarkerArray); the grid's on `~/costmap_obstacles`,
//! `~/costmap_segments`, `~/costmap_markers`. Subscribed only when `pose_source` or
//! `obstacle_source` asks for them. What the messages mean is
//! [`super::tf_scan::TfScanInputs`]'s; this file only moves them.

use super::logic::NodeLogic;
use super::params::{NodeParams, PoseSource};
use super::tf_scan::{Fed, SeenObstacles, TfScanInputs, is_foreign};
use crate::ros::wire::endpoints::{EndpointError, Publisher, advertise, best_effort, subscribe};
use crate::ros::wire::logging::Logger;
use crate::ros::wire::messages::{CircleObstacleArray, Path, PoseStamped, SegmentObstacleArray};
use crate::ros::wire::ros_args::Names;
use crate::ros::wire::tf_scan_adapters::{circles_message, markers, segments_message};
use crate::ros::wire::tf_scan_messages::{LaserScan, MarkerArray, OccupancyGrid, TFMessage};
use ros2_client::qos::{Durability, History, QosProfile, WhenFull};
use ros2_client::{Node, Subscription};

macro_rules! ros2_message {
    ($($t:ident),*) => { $(impl ros2_client::Message for crate::ros::wire::tf_scan_messages::$t {})* };
}
ros2_message!(TFMessage, LaserScan, MarkerArray, OccupancyGrid);

/// Reliable, keep-last 100, volatile (`/tf`) or transient local (`/tf_static`), as tf2_ros.
pub fn tf_qos(transient_local: bool) -> QosProfile {
    QosProfile::subscription_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(if transient_local {
            Durability::TransientLocal
        } else {
            Durability::Volatile
        })
        .history(History::KeepLast { depth: 100 })
}

/// Reliable, keep-last 1, transient local: what Nav2's costmaps and `map_server` offer (a
/// late joiner still gets the last grid).
pub fn costmap_qos() -> QosProfile {
    QosProfile::subscription_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

/// Shortest interval between two /rosout reports of TF or scan trouble (s).
const REPORT_PERIOD_S: f64 = 1.0;

/// Where one source's obstacles are shown: circles, walls, markers.
struct Shown {
    circles: Publisher<CircleObstacleArray>,
    segments: Publisher<SegmentObstacleArray>,
    markers: Publisher<MarkerArray>,
}

impl Shown {
    /// `~/{prefix}_obstacles`, `~/{prefix}_segments`, `~/{prefix}_markers`.
    fn advertise(node: &mut Node, names: &Names, prefix: &str) -> Result<Shown, EndpointError> {
        let topic = |what: &str| format!("~/{prefix}_{what}");
        Ok(Shown {
            circles: advertise(node, names, &topic("obstacles"), best_effort(5))?,
            segments: advertise(node, names, &topic("segments"), best_effort(5))?,
            markers: advertise(node, names, &topic("markers"), best_effort(5))?,
        })
    }

    fn publish(&self, o: &SeenObstacles, ns: &str) {
        let _ = self
            .circles
            .publish(circles_message(&o.obstacles.circles, &o.header));
        let _ = self
            .segments
            .publish(segments_message(&o.obstacles.segments, &o.header));
        let _ = self.markers.publish(markers(&o.obstacles, &o.header, ns));
    }
}

/// The subscriptions (none when not asked for), apart so that their streams can borrow
/// them while [`TfScanIo`] handles what they bring.
pub struct TfScanSubs {
    pub tf: Option<Subscription<TFMessage>>,
    pub tf_static: Option<Subscription<TFMessage>>,
    pub scan: Option<Subscription<LaserScan>>,
    pub costmap: Option<Subscription<OccupancyGrid>>,
}

/// The publishers and the buffer.
pub struct TfScanIo {
    tf_on: bool,
    scan_out: Option<Shown>,
    costmap_out: Option<Shown>,
    inputs: TfScanInputs,
    last_report: Option<f64>,
}

impl TfScanIo {
    /// The endpoints `params` need (none by default: today's topics only).
    pub fn new(
        node: &mut Node,
        names: &Names,
        p: &NodeParams,
    ) -> Result<(TfScanIo, TfScanSubs), EndpointError> {
        let (scan_on, costmap_on) = (p.obstacle_source.scan, p.obstacle_source.costmap);
        let tf_on = p.pose_source == PoseSource::Tf || scan_on || costmap_on;
        let (tf, tf_static) = if tf_on {
            (
                Some(subscribe(node, names, "/tf", tf_qos(false))?),
                Some(subscribe(node, names, "/tf_static", tf_qos(true))?),
            )
        } else {
            (None, None)
        };
        let (scan, scan_out) = if scan_on {
            (
                Some(subscribe(node, names, "scan", best_effort(5))?),
                Some(Shown::advertise(node, names, "scan")?),
            )
        } else {
            (None, None)
        };
        let (costmap, costmap_out) = if costmap_on {
            (
                Some(subscribe(node, names, "costmap", costmap_qos())?),
                Some(Shown::advertise(node, names, "costmap")?),
            )
        } else {
            (None, None)
        };
        let io = TfScanIo {
            tf_on,
            scan_out,
            costmap_out,
            inputs: TfScanInputs::default(),
            last_report: None,
        };
        Ok((
            io,
            TfScanSubs {
                tf,
                tf_static,
                scan,
                costmap,
            },
        ))
    }

    fn report(&mut self, log: &Logger, what: &str, now: f64) {
        if self.last_report.is_none_or(|t| now - t >= REPORT_PERIOD_S) {
            self.last_report = Some(now);
            log.warn(what);
        }
    }

    /// `/tf` or `/tf_static` ([`TfScanInputs::feed_tf`]). True when the logic got a pose
    /// (a tick is due).
    pub fn on_tf(
        &mut self,
        msg: &TFMessage,
        is_static: bool,
        logic: &mut NodeLogic,
        log: &Logger,
        now: f64,
    ) -> bool {
        let fed = self.inputs.feed_tf(msg, is_static, logic, now);
        self.done(fed, log, now)
    }

    /// Before every tick ([`TfScanInputs::check_pose`]).
    pub fn on_tick(&mut self, logic: &mut NodeLogic, log: &Logger, now: f64) {
        if self.tf_on {
            let fed = self.inputs.check_pose(logic, now);
            self.done(fed, log, now);
        }
    }

    /// `scan` ([`TfScanInputs::feed_scan`]).
    pub fn on_scan(&mut self, msg: LaserScan, logic: &mut NodeLogic, log: &Logger, now: f64) {
        let fed = self.inputs.feed_scan(msg, logic, now);
        self.done(fed, log, now);
    }

    /// `costmap` ([`TfScanInputs::feed_costmap`]).
    pub fn on_costmap(
        &mut self,
        msg: &OccupancyGrid,
        logic: &mut NodeLogic,
        log: &Logger,
        now: f64,
    ) {
        let mut fed = self.inputs.feed_costmap(msg, logic, now);
        if let (Some(o), Some(out)) = (fed.obstacles.take(), &self.costmap_out) {
            out.publish(&o, "costmap_obstacles");
        }
        self.done(fed, log, now);
    }

    /// Reports what went wrong and publishes a scan's obstacles (handed to the logic on
    /// `scan`, or on `/tf` for a scan that waited for its transform); whether a pose came.
    fn done(&mut self, fed: Fed, log: &Logger, now: f64) -> bool {
        if let Some(w) = fed.warnings.first() {
            self.report(log, w, now);
        }
        if let (Some(o), Some(out)) = (&fed.obstacles, &self.scan_out) {
            out.publish(o, "scan_obstacles");
        }
        fed.pose
    }

    /// A goal in another frame moved into `frame_id` through TF (unchanged otherwise, or
    /// when TF cannot move it: the logic then refuses its frame).
    pub fn goal<I, E>(
        &mut self,
        m: Result<(PoseStamped, I), E>,
        logic: &NodeLogic,
        log: &Logger,
        now: f64,
    ) -> Result<(PoseStamped, I), E> {
        match m {
            Ok((g, i)) if self.tf_on && is_foreign(&g.header, logic.params()) => {
                match self.inputs.goal_into_global(&g, logic.params()) {
                    Ok(moved) => Ok((moved, i)),
                    Err(e) => {
                        self.report(log, &format!("goal in `{}`: {e}", g.header.frame_id), now);
                        Ok((g, i))
                    }
                }
            }
            other => other,
        }
    }

    /// A plan in another frame, as [`goal`](Self::goal).
    pub fn plan<I, E>(
        &mut self,
        m: Result<(Path, I), E>,
        logic: &NodeLogic,
        log: &Logger,
        now: f64,
    ) -> Result<(Path, I), E> {
        match m {
            Ok((p, i)) if self.tf_on && is_foreign(&p.header, logic.params()) => {
                match self.inputs.plan_into_global(&p, logic.params()) {
                    Ok(moved) => Ok((moved, i)),
                    Err(e) => {
                        self.report(log, &format!("plan in `{}`: {e}", p.header.frame_id), now);
                        Ok((p, i))
                    }
                }
            }
            other => other,
        }
    }
}
