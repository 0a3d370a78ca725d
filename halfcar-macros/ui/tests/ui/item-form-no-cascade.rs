use halfcar_core::{Model, halfcar};

halfcar! {
    /// Rear axle listed first.
    pub struct Apc8x8 { axles: [-2.38, 0.79, -0.79, 2.38] }
}

fn main() {
    // The struct still exists, with its 4 axles, so this type-checks.
    let car = Apc8x8::paper();
    let x: [f64; Apc8x8::STATES] = car.zero_state();
    let mut dx = [0.0; 12];
    car.derivative(&x, &[0.0; 4], &mut dx);
}
