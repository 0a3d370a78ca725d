//! [`simulate_lanes`], the batch API: runs `L` [`Scenario`]s together and hands the samples to
//! a [`LaneObserver`].

use super::engine::Batch;
use super::observer::LaneObserver;
use super::scenario::Scenario;
use crate::error::SimError;
use crate::integrate::stop::outcome;
use crate::integrate::{Method, SimOptions};
use crate::model::LaneModel;
use crate::road::Road;

/// Simulates `L` scenarios together with classic RK4 (`opts.method` must be [`Method::Rk4`];
/// `opts.speed` is ignored for each lane's own) and hands the samples, at `t = k dt`, to
/// `observer`: an array `[O; L]` of ordinary [`Observer`](crate::Observer)s (lane `j`'s samples to `O[j]`), or a
/// [`LaneObserver`] that reads all lanes at once (such as [`LanePeaks`](super::LanePeaks), which keeps them in
/// SIMD lanes too). Allocates only before the time loop.
///
/// Errors as [`simulate`](crate::simulate) would for the first lane that fails validation, or
/// the first non-finite state; [`SimError::Unsupported`] for a method other than RK4, or for
/// lanes whose axle layouts differ (possible with [`RuntimeModel`](crate::RuntimeModel)s: one
/// batch runs one layout).
pub fn simulate_lanes<M: LaneModel, R: Road + ?Sized, O: LaneObserver<L>, const L: usize>(
    lanes: [Scenario<'_, M, R>; L],
    opts: &SimOptions,
    observer: &mut O,
) -> Result<(), SimError> {
    if opts.method != Method::Rk4 {
        return Err(SimError::Unsupported {
            what: format!("method {} in batched lanes", opts.method.name()),
            why: "lanes step by rk4 only: run other methods one at a time with simulate",
        });
    }
    let layout = lanes.first().map(|s| s.model.positions());
    if let Some(j) = lanes
        .iter()
        .position(|s| Some(s.model.positions()) != layout)
    {
        return Err(SimError::Unsupported {
            what: format!(
                "lane {} with axles {:?} in a batch whose lane 1 has axles {:?}",
                j + 1,
                lanes[j].model.positions(),
                layout.unwrap_or_default()
            ),
            why: "the lanes of a batch share one axle layout: run other layouts in batches of their own",
        });
    }
    if lanes.iter().any(|s| s.model.contact() != opts.contact) {
        // The options' contact law, on copies of the lanes' vehicles.
        let models = lanes.map(|s| {
            let mut m = s.model.clone();
            m.set_contact(opts.contact);
            m
        });
        if models.iter().all(|m| m.contact() == opts.contact) {
            let own: [Scenario<'_, M, R>; L] = core::array::from_fn(|j| Scenario {
                model: &models[j],
                ..lanes[j]
            });
            return simulate_lanes(own, opts, observer);
        }
    }
    if let Some(j) = lanes
        .iter()
        .position(|s| s.model.params().nonlinear.tyre_radius.is_some())
    {
        return Err(SimError::Unsupported {
            what: format!("lane {} with a tyre radius in batched lanes", j + 1),
            why: "the tyre envelope is a road of its own per radius: run enveloping tyres one at a time with simulate",
        });
    }
    for lane in &lanes {
        let own = SimOptions {
            speed: lane.speed,
            ..opts.clone()
        };
        own.validate(lane.model)?;
    }
    let mut run = Batch::new(&lanes, opts);
    outcome(run.rk4_dispatch(observer))?;
    observer.finish();
    Ok(())
}
