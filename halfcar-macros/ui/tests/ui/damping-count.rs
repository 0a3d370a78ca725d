use halfcar_core::halfcar;

halfcar! {
    pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] }
}

fn main() {
    let mut car = Apc8x8::paper();
    // Four axles, three coefficients: a compile error, not a run-time one.
    car.set_damping([30e3; 3]).unwrap();
}
