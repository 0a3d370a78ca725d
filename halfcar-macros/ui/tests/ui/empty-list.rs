use halfcar_core::{Model, halfcar};

fn simulate<M: Model>(model: &M) -> usize {
    model.axles()
}

fn main() {
    let car = halfcar!(axles: []);
    simulate(&car);
}
