use halfcar_core::{Model, halfcar};

const FRONT: f64 = 2.38;

fn main() {
    let car = halfcar!(axles: [FRONT, 0.79, -0.79, -FRONT]);
    let x: [f64; 12] = car.zero_state();
    let _ = x;
}
