# hmLib: the human model, motion and activity layer (C++17 on Eigen), over trackLib's contracts.
# (sources listed as they are written)
