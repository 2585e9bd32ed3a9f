//! The simulator's service client (`SimNode::call`, used by `demo --learning` for
//! `~/set_learning` and `~/save_model`) against a server that answers late. ROS_DOMAIN_ID 151.

use reflex_nav::ros::sim::dds_task::{CALL_RETRY, SimNode, SimSetup};
use reflex_nav::ros::wire::endpoints::{join, reliable};
use reflex_nav::ros::wire::messages::{SetBoolRequest, SuccessResponse};
use reflex_nav::ros::wire::ros_args::{Names, parse};
use ros2_client::log::LogLevel;
use ros2_client::{Name, ServiceMapping, ServiceTypeName};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

const DOMAIN: u16 = 151;

fn names(node: &str) -> Names {
    let args = parse(&[]).unwrap_or_else(|e| panic!("{e}"));
    Names::new(&args, node).unwrap_or_else(|e| panic!("{e}"))
}

/// A `std_srvs/SetBool` server at `/late/set_learning` (rmw_fastrtps' mapping, as the node
/// offers it) that answers only the first request it gets, `delay` after it came; it counts
/// the requests. Runs until `stop`.
fn late_server(delay: Duration, requests: Arc<AtomicUsize>, stop: Arc<AtomicBool>) {
    let (_ctx, mut node, _log) =
        join(DOMAIN, &names("late"), LogLevel::Warn).unwrap_or_else(|e| panic!("{e}"));
    let name = Name::parse("/late/set_learning").unwrap_or_else(|e| panic!("{e:?}"));
    let server = node
        .create_server::<SetBoolRequest, SuccessResponse>(
            ServiceMapping::Enhanced,
            &name,
            &ServiceTypeName::new("std_srvs", "SetBool"),
            reliable(10),
            reliable(10),
        )
        .unwrap_or_else(|e| panic!("{e:?}"));
    let mut first: Option<(ros2_client::service::RmwRequestId, Instant)> = None;
    while !stop.load(Ordering::SeqCst) {
        while let Ok(Some((id, _req))) = server.receive_request() {
            requests.fetch_add(1, Ordering::SeqCst);
            first.get_or_insert((id, Instant::now()));
        }
        if let Some((id, at)) = first
            && at.elapsed() >= delay
        {
            let answer = SuccessResponse {
                success: true,
                message: "the first request's answer".into(),
            };
            server
                .send_response(id, answer)
                .unwrap_or_else(|e| panic!("{e:?}"));
            first = Some((id, Instant::now() + Duration::from_secs(3600)));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

#[test]
fn a_reply_that_came_after_the_retry_was_lost_and_the_call_timed_out() {
    // The first reply comes 3 retry periods late; later requests are never answered.
    let delay = CALL_RETRY * 3;
    let requests = Arc::new(AtomicUsize::new(0));
    let stop = Arc::new(AtomicBool::new(false));
    let server = {
        let (r, s) = (requests.clone(), stop.clone());
        std::thread::spawn(move || late_server(delay, r, s))
    };
    let mut sim = SimNode::new(SimSetup {
        names: names("sim"),
        domain_id: DOMAIN,
        clock: false,
        publish_pose: true,
        publish_odom: false,
        log_level: LogLevel::Warn,
        laser: None,
    })
    .unwrap_or_else(|e| panic!("{e}"));
    let started = Instant::now();
    let answer = sim.set_learning("/late/set_learning", true, Duration::from_secs(20));
    stop.store(true, Ordering::SeqCst);
    let _ = server.join();
    let message = answer.unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(message, "the first request's answer");
    assert!(
        started.elapsed() >= delay,
        "answered after {:?}",
        started.elapsed()
    );
    assert!(
        requests.load(Ordering::SeqCst) >= 2,
        "the request was sent again while no reply came ({} requests)",
        requests.load(Ordering::SeqCst)
    );
}
