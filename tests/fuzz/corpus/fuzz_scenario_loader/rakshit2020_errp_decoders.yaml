# Offline evaluation of the MI+ErrP baseline's ErrP decoder (Rakshit 2020's ref. [14], Table XI:
# CAR, AAR features, linear SVM on Fz FCz Cz, 1-10 Hz; errp_decoder.hpp) beside the field's ERP
# methods on the same band: the ERP waveform + shrinkage LDA, xDAWN + shrinkage LDA (the ErrP's
# strongest method in bcisim, online.errp_source: strongest) and the xDAWN covariances + tangent
# space + LR. The calibration session is the MI+ErrP person's (rakshit2020_mi_errp.yaml): ten
# electrodes with FCz, and each seen crossing elicits a P300 and an ErrP. Paper 1 gives no figure
# for this decoder (Table V has none), so the summary prints n/a in the paper's column.
extends: rakshit2020_decoders.yaml
name: rakshit2020_errp_decoders
description: >-
  The MI+ErrP baseline's ErrP decoder (AAR + linear SVM) and the reference ERP methods on its
  band, evaluated offline on ten simulated subjects of the MI+ErrP person.
eeg:
  channels: [Fz, FCz, C3, C4, Cz, P3, P4, Pz, O1, O2]
person:
  crossing_erps: [p300, errp]
evaluation:
  decoders: [errp]
