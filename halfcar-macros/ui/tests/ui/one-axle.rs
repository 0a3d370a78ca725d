use halfcar_core::{Model, halfcar};

fn main() {
    let car = halfcar!(axles: [1.2]);
    let _ = car.params();
}
