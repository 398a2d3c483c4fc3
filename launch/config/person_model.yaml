# Person model from train_person_model: 300 samples from seed 100000, downscale 2; 228 positives, 25 negatives; threshold keeps 0.978 of positives, 0.520 of negatives.
# Hu invariants of the head-shoulder part, each -log10|h|.
hu_mean: [0.70991081, 2.7854768, 2.87474585, 4.41560211, 8.21451045, 5.94705356, 8.5995312]
hu_stddev: [0.05, 0.811709377, 0.332608038, 0.565160548, 0.968825019, 0.934941133, 0.913978897]
distance_threshold: 2.00145035
samples: 228
