use halfcar_core::{Model, halfcar};

fn main() {
    let car = halfcar!(axles: [2.38, "a", rear, -2.38]);
    let x: [f64; 12] = car.zero_state();
    let _ = x;
}
