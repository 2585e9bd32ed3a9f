//! A speed limit as Nav2's speed filter publishes it (nav2_msgs/msg/SpeedLimit): a
//! percentage of the robot's maximum speed or an absolute speed (m/s), 0 meaning no limit
//! (nav2_costmap_2d's `NO_SPEED_LIMIT`). controller_server.cpp hands it to its controllers'
//! `setSpeedLimit`, which (as regulated_pure_pursuit_controller.cpp does) scale their base
//! maximum by the percentage or use the absolute value. Here it caps the node's `max_speed`
//! and never raises it. Nav2 does not check the value; this refuses one that is not a
//! speed (NaN, infinite, negative, a percentage above 100), and the caller keeps the last
//! good limit.

/// Why a speed limit is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpeedLimitError {
    #[error("speed_limit {0} is not finite")]
    NotFinite(f64),
    #[error("speed_limit {0} is below zero")]
    Negative(f64),
    #[error("speed_limit {0} % is above 100 %")]
    AboveHundredPercent(f64),
}

/// A valid speed limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedLimit {
    /// `limit` is a percentage of the maximum speed (else m/s).
    pub percentage: bool,
    /// 0: no limit.
    pub limit: f64,
}

impl SpeedLimit {
    /// The limit, if it is one.
    pub fn new(percentage: bool, limit: f64) -> Result<SpeedLimit, SpeedLimitError> {
        if !limit.is_finite() {
            return Err(SpeedLimitError::NotFinite(limit));
        }
        if limit < 0.0 {
            return Err(SpeedLimitError::Negative(limit));
        }
        if percentage && limit > 100.0 {
            return Err(SpeedLimitError::AboveHundredPercent(limit));
        }
        Ok(SpeedLimit { percentage, limit })
    }

    /// The speed cap (m/s) under this limit for a robot whose maximum is `max_speed`.
    pub fn cap(&self, max_speed: f64) -> f64 {
        if self.limit == 0.0 {
            max_speed
        } else if self.percentage {
            max_speed * self.limit / 100.0
        } else {
            self.limit.min(max_speed)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_percentage_scales_max_speed_and_an_absolute_limit_caps_it() {
        let half = SpeedLimit::new(true, 50.0).unwrap();
        assert_eq!(half.cap(0.8), 0.4);
        let slow = SpeedLimit::new(false, 0.3).unwrap();
        assert_eq!(slow.cap(0.8), 0.3);
        // Above the robot's maximum: the maximum (a limit never raises it).
        assert_eq!(SpeedLimit::new(false, 2.0).unwrap().cap(0.8), 0.8);
        assert_eq!(SpeedLimit::new(true, 100.0).unwrap().cap(0.8), 0.8);
    }

    #[test]
    fn zero_is_no_limit_in_either_unit() {
        assert_eq!(SpeedLimit::new(true, 0.0).unwrap().cap(0.8), 0.8);
        assert_eq!(SpeedLimit::new(false, 0.0).unwrap().cap(0.8), 0.8);
    }

    #[test]
    fn nan_infinite_negative_and_over_100_percent_are_refused() {
        assert!(matches!(
            SpeedLimit::new(false, f64::NAN),
            Err(SpeedLimitError::NotFinite(_))
        ));
        assert!(SpeedLimit::new(true, f64::INFINITY).is_err());
        assert_eq!(
            SpeedLimit::new(false, -1.0),
            Err(SpeedLimitError::Negative(-1.0))
        );
        assert_eq!(
            SpeedLimit::new(true, 100.5),
            Err(SpeedLimitError::AboveHundredPercent(100.5))
        );
        assert!(SpeedLimit::new(false, 100.5).is_ok(), "150 m/s is a speed");
    }
}
