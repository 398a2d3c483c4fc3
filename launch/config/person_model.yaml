# Person model from train_person_model: 300 samples from seed 100000, downscale 2; 234 positives, 12 negatives; threshold keeps 0.987 of positives, 0.500 of negatives.
# Hu invariants of the head-shoulder part, each -log10|h|.
hu_mean: [0.682546252, 2.63046023, 2.70001795, 4.04764895, 7.50798533, 5.45631412, 8.12607246]
hu_stddev: [0.05, 0.893360024, 0.369887853, 0.42967833, 0.778344911, 0.829789344, 0.809066104]
distance_threshold: 2.01253041
samples: 234
