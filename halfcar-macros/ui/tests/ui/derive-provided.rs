use halfcar_core::{Model, halfcar};

halfcar! {
    /// A carrier that also wants to be hashed by its layout.
    #[derive(Clone, Copy, Default)]
    pub struct Carrier { axles: [2.38, 0.79, -0.79, -2.38] }
}

fn main() {
    // No cascade: the struct still exists, with the macro's own Clone and Default.
    let car = Carrier::default().clone();
    let x: [f64; 12] = car.zero_state();
    let _ = x;
}
