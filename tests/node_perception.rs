//! The node perceives every surface and has a body (issue 22), without DDS: scans and
//! occupancy grids go through the node's own TF/scan inputs into its logic, the robot moves
//! by the twists it is sent (holonomic, one control period each), and the walls it meets
//! are in no `room` and no `obstacles` topic. Times are given explicitly.

use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::{
    NodeParams, ObstacleSource, ParamError, ParamValue, PoseSource,
};
use reflex_nav::ros::node::tf_scan::TfScanInputs;
use reflex_nav::ros::wire::messages::{
    CircleObstacle, CircleObstacleArray, Header, Point as MsgPoint, Pose, PoseStamped, Quaternion,
    StepCommand, Time, Vector3,
};
use reflex_nav::ros::wire::tf_scan_messages::{
    LaserScan, MapMetaData, OccupancyGrid, TFMessage, Transform, TransformStamped,
};
use reflex_nav::training::model::{DEFAULT_MODEL, Model};
use reflex_nav::world::geometry::{Circle, Point, Room};
use reflex_nav::world::laser::{LaserParams, cast};
use reflex_nav::world::scene::Scene;
use reflex_nav::world::segment::Segment;

/// Simulated time starts here (s).
const T0: f64 = 100.0;

fn stamp(t: f64) -> Time {
    Time::from_secs_f64(T0 + t)
}

fn header(frame: &str, t: f64) -> Header {
    Header {
        stamp: stamp(t),
        frame_id: frame.into(),
    }
}

fn default_model() -> Model {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_MODEL);
    Model::load(&path).expect("the default model")
}

/// The robot at `at` (heading +x) as TF `map` -> `base_link` at time `t`.
fn tf_at(at: Point, t: f64) -> TFMessage {
    TFMessage {
        transforms: vec![TransformStamped {
            header: header("map", t),
            child_frame_id: "base_link".into(),
            transform: Transform {
                translation: Vector3 {
                    x: at.x,
                    y: at.y,
                    z: 0.0,
                },
                rotation: Quaternion::from_yaw(0.0),
            },
        }],
    }
}

/// What the laser on `base_link` sees of `world` from `at` at time `t` (1 cm noise).
fn scan_at(world: Scene, at: Point, t: f64, rng: &mut reflex_nav::rng::Rng) -> LaserScan {
    let lp = LaserParams {
        noise_sd: 0.01,
        ..LaserParams::default()
    };
    let far = Room {
        x0: -100.0,
        y0: -100.0,
        x1: 100.0,
        y1: 100.0,
    };
    LaserScan {
        header: header("base_link", t),
        angle_min: lp.angle_min() as f32,
        angle_max: (lp.angle_min() + lp.angle_increment() * (lp.beams - 1) as f64) as f32,
        angle_increment: lp.angle_increment() as f32,
        range_min: lp.range_min as f32,
        range_max: lp.range_max as f32,
        ranges: cast(at, 0.0, world, &far, &lp, rng),
        ..Default::default()
    }
}

fn goal(x: f64, y: f64) -> PoseStamped {
    let mut g = PoseStamped {
        header: header("map", 0.0),
        ..Default::default()
    };
    g.pose.position = MsgPoint { x, y, z: 0.0 };
    g
}

/// Where the robot went, and the steps it was sent.
struct Run {
    path: Vec<Point>,
    steps: Vec<StepCommand>,
}

/// Drives the node from `start` for `ticks` control periods: each period TF gives the pose,
/// `feed` the period's perception (a scan, or nothing), the robot moves by the twist.
fn drive(
    n: &mut NodeLogic,
    io: &mut TfScanInputs,
    start: Point,
    ticks: usize,
    mut feed: impl FnMut(&mut TfScanInputs, &mut NodeLogic, Point, f64),
) -> Run {
    let period = 1.0 / n.params().control_rate_hz;
    let mut at = start;
    let mut run = Run {
        path: vec![at],
        steps: Vec::new(),
    };
    for k in 0..ticks {
        let t = k as f64 * period;
        let fed = io.feed_tf(&tf_at(at, t), false, n, T0 + t);
        assert!(fed.warnings.is_empty(), "{:?}", fed.warnings);
        feed(io, n, at, T0 + t);
        let Some(out) = n.tick(T0 + t) else { continue };
        at += Point::new(out.twist.linear.x, out.twist.linear.y) * period;
        run.path.push(at);
        run.steps.push(out.step);
    }
    run
}

fn tf_params(source: ObstacleSource) -> NodeParams {
    NodeParams {
        pose_source: PoseSource::Tf,
        obstacle_source: source,
        room: None,
        ..NodeParams::default()
    }
}

/// A 6 m wall across the way from (2, 5) to the goal (8, 5).
fn wall() -> Segment {
    Segment::new(Point::new(5.0, 2.0), Point::new(5.0, 8.0))
}

fn closest(path: &[Point], s: &Segment) -> f64 {
    path.iter()
        .map(|&p| s.edge_distance(p))
        .fold(f64::INFINITY, f64::min)
}

/// Whether the path crosses the segment (from one side to the other).
fn crosses(path: &[Point], s: &Segment) -> bool {
    let side = |p: Point| (p.x - s.a.x).signum();
    path.windows(2).any(|w| {
        side(w[0]) != side(w[1]) && {
            let y = w[0].y + (w[1].y - w[0].y) * (s.a.x - w[0].x) / (w[1].x - w[0].x);
            (s.a.y.min(s.b.y)..=s.a.y.max(s.b.y)).contains(&y)
        }
    })
}

#[test]
fn regression_the_robot_drove_at_full_speed_into_a_wall_seen_only_in_the_scan() {
    // Issue 22: a straight face longer than 1.73 m stayed a segment and was dropped; the
    // path-finder and the shield saw nothing, and the robot drove into it.
    let walls = [wall()];
    let world = Scene::new(&[], &walls);
    let mut n = NodeLogic::new(tf_params(ObstacleSource::SCAN), default_model());
    n.on_goal(&goal(8.0, 5.0), 0.0).expect("goal");
    let mut io = TfScanInputs::default();
    let mut rng = reflex_nav::rng::seeded(3);
    let (mut scans, mut with_wall) = (0, 0);
    let run = drive(
        &mut n,
        &mut io,
        Point::new(2.0, 5.0),
        400,
        |io, n, at, t| {
            let fed = io.feed_scan(scan_at(world, at, t - T0, &mut rng), n, t);
            assert!(fed.warnings.is_empty(), "{:?}", fed.warnings);
            let seen = fed.obstacles.expect("placed").obstacles;
            scans += 1;
            with_wall += usize::from(!seen.segments.is_empty());
        },
    );
    // Seen as a wall, except edge-on from beyond its end.
    assert!(
        with_wall * 2 > scans,
        "a wall in {with_wall} of {scans} scans"
    );
    let near = closest(&run.path, &wall());
    let margin = n.params().safety_margin;
    println!("closest approach to the scan-only wall: {near:.3} m (safety_margin {margin})");
    assert!(!crosses(&run.path, &wall()), "drove through the wall");
    assert!(near > 0.5 * margin, "came within {near:.3} m of the wall");
    assert!(
        near < 2.0,
        "never went towards the wall ({near:.3} m): nothing was tested"
    );
}

/// An occupancy grid of `world` (0.05 m cells over [0, 10]², lethal where a cell's centre is
/// within half a cell of a wall), in `map`.
fn grid_of(walls: &[Segment]) -> OccupancyGrid {
    let (res, w) = (0.05, 200u32);
    let data = (0..w * w)
        .map(|k| {
            let (i, j) = (k % w, k / w);
            let c = Point::new((f64::from(i) + 0.5) * res, (f64::from(j) + 0.5) * res);
            let hit = walls.iter().any(|s| s.edge_distance(c) <= 0.5 * res);
            if hit { 100 } else { 0 }
        })
        .collect();
    OccupancyGrid {
        header: header("map", 0.0),
        info: MapMetaData {
            resolution: res as f32,
            width: w,
            height: w,
            origin: Pose::default(),
            ..Default::default()
        },
        data,
    }
}

#[test]
fn a_wall_in_a_costmap_stops_or_turns_the_robot_before_it() {
    let mut n = NodeLogic::new(tf_params(ObstacleSource::COSTMAP), default_model());
    n.on_goal(&goal(8.0, 5.0), 0.0).expect("goal");
    let mut io = TfScanInputs::default();
    let fed = io.feed_costmap(&grid_of(&[wall()]), &mut n, T0);
    assert!(fed.warnings.is_empty(), "{:?}", fed.warnings);
    let seen = fed.obstacles.expect("placed").obstacles;
    assert!(seen.segments.len() >= 2, "{:?}", seen.segments);
    let run = drive(&mut n, &mut io, Point::new(2.0, 5.0), 400, |_, _, _, _| {});
    let near = closest(&run.path, &wall());
    println!("closest approach to the costmap wall: {near:.3} m");
    assert!(!crosses(&run.path, &wall()), "drove through the wall");
    // The grid's wall is a cell thick (its outline 2.5 cm either side of the line).
    assert!(
        near > 0.5 * n.params().safety_margin,
        "came within {near:.3} m"
    );
    assert!(near < 2.0, "never went towards the wall ({near:.3} m)");
}

fn circles(list: &[Circle]) -> CircleObstacleArray {
    CircleObstacleArray {
        header: header("map", 0.0),
        obstacles: list
            .iter()
            .map(|c| CircleObstacle {
                center: MsgPoint {
                    x: c.center.x,
                    y: c.center.y,
                    z: 0.0,
                },
                radius: c.radius,
                velocity: Vector3::default(),
            })
            .collect(),
    }
}

/// The closest the robot's centre came to the edge of `c` driving from (2, 5) to (8, 5),
/// with `robot_radius` and a small shield margin.
fn closest_to_post(robot_radius: f64, c: Circle) -> f64 {
    let params = NodeParams {
        obstacle_source: ObstacleSource::TOPIC,
        robot_radius,
        safety_margin: 0.05,
        ..tf_params(ObstacleSource::TOPIC)
    };
    let mut n = NodeLogic::new(params, default_model());
    n.on_goal(&goal(8.0, 5.0), 0.0).expect("goal");
    n.on_obstacles(&circles(&[c]), 0.0).expect("obstacles");
    let mut io = TfScanInputs::default();
    let run = drive(&mut n, &mut io, Point::new(2.0, 5.0), 400, |_, _, _, _| {});
    run.path
        .iter()
        .map(|p| c.edge_distance(*p))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn robot_radius_keeps_the_bodys_edge_off_an_obstacle() {
    // A post just off the straight line to the goal: a point robot brushes past it.
    let post = Circle::new(5.0, 5.3, 0.5);
    let point = closest_to_post(0.0, post);
    let body = closest_to_post(0.2, post);
    println!("closest centre-to-edge: point robot {point:.3} m, robot_radius 0.2 {body:.3} m");
    assert!(
        body >= 0.2,
        "the body's edge came within {:.3} m",
        body - 0.2
    );
    assert!(
        body - point > 0.1,
        "the body did not move the path out: {point:.3} vs {body:.3}"
    );
}

#[test]
fn the_body_is_counted_once_in_the_room_and_in_the_steps_clearance() {
    let mut p = NodeParams {
        robot_radius: 0.3,
        ..NodeParams::default()
    };
    let r = p.free_room();
    assert_eq!((r.x0, r.y0, r.x1, r.y1), (0.3, 0.3, 9.7, 9.7));
    // A footprint wins over robot_radius, through its circumscribed radius.
    let square = ParamValue::String("[[0.3, 0.4], [0.3, -0.4], [-0.3, -0.4], [-0.3, 0.4]]".into());
    p.set("footprint", &square, true).expect("a polygon");
    assert!((p.body_radius() - 0.5).abs() < 1e-12);
    // No room: no walls at all.
    p.set("room", &ParamValue::DoubleArray(vec![]), true)
        .expect("room: []");
    assert_eq!(p.room, None);
    assert_eq!(p.get("room"), Some(ParamValue::DoubleArray(vec![])));
    assert!(p.free_room().x1.is_infinite());
}

#[test]
fn a_bad_footprint_or_negative_radius_is_refused_and_the_params_kept() {
    let mut p = NodeParams::default();
    let before = p.clone();
    for bad in [
        "[[0, 0], [1, 0]]",
        "[[0, 0], [1, 0], [2, 0]]",
        "0.2",
        "[[0, 0], [2, 2], [2, 0], [0, 1]]",
    ] {
        let e = p
            .set("footprint", &ParamValue::String(bad.into()), true)
            .expect_err(bad);
        assert!(matches!(e, ParamError::Invalid { .. }), "{bad}: {e}");
    }
    let e = p
        .set("robot_radius", &ParamValue::Double(-0.1), true)
        .expect_err("negative");
    assert!(e.to_string().contains(">= 0"), "{e}");
    assert_eq!(p, before);
}

#[test]
fn a_bad_occupancy_grid_is_refused_with_the_reason_and_the_last_good_obstacles_kept() {
    let mut n = NodeLogic::new(tf_params(ObstacleSource::COSTMAP), default_model());
    n.on_goal(&goal(8.0, 5.0), 0.0).expect("goal");
    let mut io = TfScanInputs::default();
    let good = grid_of(&[wall()]);
    assert!(io.feed_costmap(&good, &mut n, T0).warnings.is_empty());
    io.feed_tf(&tf_at(Point::new(4.0, 5.0), 0.0), false, &mut n, T0);
    let before = n.tick(T0).expect("a step");
    let mut short = good.clone();
    short.data.pop();
    let mut flat = good.clone();
    flat.info.resolution = 0.0;
    let mut nan = good.clone();
    nan.info.resolution = f32::NAN;
    let mut lost = good.clone();
    lost.header.frame_id = "nowhere".into();
    let bad = [
        (short, "data has 39999 cells, width x height is 200 x 200"),
        (flat, "resolution 0 m is not a positive number"),
        (nan, "resolution NaN m"),
        (lost, "nowhere"),
    ];
    for (grid, why) in bad {
        let fed = io.feed_costmap(&grid, &mut n, T0 + 0.5);
        assert!(fed.obstacles.is_none());
        assert!(
            fed.warnings.iter().any(|w| w.contains(why)),
            "{why}: {:?}",
            fed.warnings
        );
    }
    // The same pose again (a new stamp): the same step, from the good grid's wall.
    io.feed_tf(&tf_at(Point::new(4.0, 5.0), 1.0), false, &mut n, T0 + 1.0);
    let after = n.tick(T0 + 1.0).expect("a step");
    assert_eq!(after.step.signals, before.step.signals);
    assert_eq!(after.step.displacement, before.step.displacement);
}
