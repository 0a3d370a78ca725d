use halfcar_core::{Model, halfcar};

fn main() {
    let car = halfcar!([2.38, -2.38]);
    // The model stands in with its 2 axles: no further errors below.
    let x: [f64; 8] = car.zero_state();
    let mut dx = car.zero_state();
    car.derivative(&x, &[0.0; 2], &mut dx);
}
