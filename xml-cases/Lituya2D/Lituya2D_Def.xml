<?xml version="1.0" encoding="UTF-8" ?>
<!-- Simplified Lituya Bay (Fritz 2001, the 1:675 Gilbert Inlet experiment at prototype scale), 2D section.
     Origin where the still water (z = 0) meets the slide slope; both slopes 45 degrees; still water 122 m deep.
     The resolution is the one constant dp of <definition> (or `-dp:` on the command line); every
     thickness below follows from it. Sources and every assumption: README.md next to this file. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Water" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="1: rhop0 everywhere (DualSPHysics-NNewtonian sets each phase's density at start anyway)" />
            <hswl value="0" auto="true" units_comment="metres (m)" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" units_comment="m/s" />
            <coefsound value="1" />
            <speedsound value="600" auto="false" comment="About 9 times the slide's impact speed (67 m/s)" units_comment="m/s" />
            <coefh value="1.0" comment="h = coefh*sqrt(2)*dp in 2D" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="8" units_comment="metres (m)">
                <pointmin x="-800" y="0" z="-160" />
                <pointmax x="2400" y="0" z="1100" />
            </definition>
            <commands>
                <!-- The walls' surface for mDBC (rsph run ... -mdbc, -mdbc_noslip, -mdbc_freeslip): the ground line
                     offset by Dp/2 towards the water (mitred at the corners), drawn as shapes only and written
                     to [CaseName]_hdp_Actual.vtk, from which <normals> gives each wall particle within 2h of it
                     its normal. The file's walls are DBC (Boundary 1); the normals cost a DBC run nothing. -->
                <list name="GeometryForNormals">
                    <setactive drawpoints="0" drawshapes="1" />
                    <setshapemode>actual | bound</setshapemode>
                    <setmkbound mk="0" />
                    <drawextrude closed="false">
                        <point x="#-640+0.353553*Dp" y="-1" z="#640+0.353553*Dp" />
                        <point x="#122+0.207107*Dp" y="-1" z="#-122+0.500000*Dp" />
                        <point x="#1172-0.207107*Dp" y="-1" z="#-122+0.500000*Dp" />
                        <point x="#2294-0.353553*Dp" y="-1" z="#1000+0.353553*Dp" />
                        <extrude x="0" y="2" z="0" />
                    </drawextrude>
                    <shapeout file="hdp" />
                    <resetdraw />
                    <setactive drawpoints="1" drawshapes="0" />
                </list>
                <mainlist>
                    <runlist name="GeometryForNormals" />
                    <newvar Bt="#4*Dp" _rem="Wall thickness measured vertically: 4 particles in every column (2.8 dp across a 45 degree slope, beyond the kernel's 2h = 2.83 dp)" />
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <!-- Water: the basin below z = 0 (bottom 1050 m wide, 143,016 m2) -->
                    <drawprism>
                        <point x="0" y="-1" z="0" />
                        <point x="122" y="-1" z="-122" />
                        <point x="1172" y="-1" z="-122" />
                        <point x="1294" y="-1" z="0" />
                        <point x="0" y="1" z="0" />
                        <point x="122" y="1" z="-122" />
                        <point x="1172" y="1" z="-122" />
                        <point x="1294" y="1" z="0" />
                    </drawprism>
                    <setmkfluid mk="1" />
                    <!-- Slide at impact (Fritz 2001): 748 m along the slope by 80.5 m across it (60,214 m2), its lower front corner at the origin -->
                    <drawprism>
                        <point x="0" y="-1" z="0" />
                        <point x="56.9221" y="-1" z="56.9221" />
                        <point x="-471.9938" y="-1" z="585.838" />
                        <point x="-528.9159" y="-1" z="528.9159" />
                        <point x="0" y="1" z="0" />
                        <point x="56.9221" y="1" z="56.9221" />
                        <point x="-471.9938" y="1" z="585.838" />
                        <point x="-528.9159" y="1" z="528.9159" />
                    </drawprism>
                    <setmkbound mk="0" />
                    <!-- Slide slope, 45 degrees, up to z = 640 -->
                    <drawprism>
                        <point x="-640" y="-1" z="640" />
                        <point x="122" y="-1" z="-122" />
                        <point x="122" y="-1" z="#-122-Bt" />
                        <point x="-640" y="-1" z="#640-Bt" />
                        <point x="-640" y="1" z="640" />
                        <point x="122" y="1" z="-122" />
                        <point x="122" y="1" z="#-122-Bt" />
                        <point x="-640" y="1" z="#640-Bt" />
                    </drawprism>
                    <!-- Basin floor at z = -122 from x = 122 to 1172 -->
                    <drawprism>
                        <point x="#122-Bt" y="-1" z="-122" />
                        <point x="#1172+Bt" y="-1" z="-122" />
                        <point x="#1172+Bt" y="-1" z="#-122-Bt" />
                        <point x="#122-Bt" y="-1" z="#-122-Bt" />
                        <point x="#122-Bt" y="1" z="-122" />
                        <point x="#1172+Bt" y="1" z="-122" />
                        <point x="#1172+Bt" y="1" z="#-122-Bt" />
                        <point x="#122-Bt" y="1" z="#-122-Bt" />
                    </drawprism>
                    <!-- Opposite slope, 45 degrees, from x = 1172 up to z = 1000 (run-up 524 m measured; a thin sheet climbs far higher at coarse dp) -->
                    <drawprism>
                        <point x="1172" y="-1" z="-122" />
                        <point x="2294" y="-1" z="1000" />
                        <point x="2294" y="-1" z="#1000-Bt" />
                        <point x="1172" y="-1" z="#-122-Bt" />
                        <point x="1172" y="1" z="-122" />
                        <point x="2294" y="1" z="1000" />
                        <point x="2294" y="1" z="#1000-Bt" />
                        <point x="1172" y="1" z="#-122-Bt" />
                    </drawprism>
                    <shapeout file="Basin" />
                </mainlist>
            </commands>
        </geometry>
        <initials>
            <velocity mkfluid="1" x="47.3762" y="0" z="-47.3762" comment="67 m/s down the slope" units_comment="m/s" />
        </initials>
        <normals>
            <norgeometry>
                <geometryfile file="[CaseName]_hdp_Actual.vtk" />
                <distanceh v="2.0" />
            </norgeometry>
        </normals>
    </casedef>
    <execution>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="1000" comment="Water" />
                    <csound value="600" units_comment="m/s" />
                    <visco value="1e-6" comment="Kinematic viscosity of water (m2/s)" />
                    <tau_yield value="0" />
                    <HBP_m value="0" />
                    <HBP_n value="1" />
                    <phasetype value="0" />
                </phase>
                <phase mkfluid="1">
                    <rhop value="2640" comment="Slide density (Fritz 2001 granular material at prototype scale)" />
                    <csound value="600" units_comment="m/s" />
                    <visco value="0.3" comment="mu_H/rho = 792 Pa s / 2640 kg/m3 (m2/s)" />
                    <tau_yield value="520.7" comment="tau_y/rho = 1.375 MPa / 2640 kg/m3 (Pa m3/kg): Mohr-Coulomb, c = 0, phi = 43 deg, sigma = rho g 80.5 m cos 45" />
                    <HBP_m value="10" comment="Papanastasiou exponent (s)" />
                    <HBP_n value="1" />
                    <phasetype value="0" />
                </phase>
            </nnphases>
            <gauges>
                <default>
                    <output value="true" />
                    <computedt value="0.1" units_comment="s" />
                    <outputdt value="0.1" units_comment="s" />
                </default>
                <swl name="x885">
                    <pointdp coefdp="0.5" comment="Check points every dp/2" />
                    <point0 x="885" y="0" z="-121" units_comment="m" />
                    <point2 x="885" y="0" z="600" units_comment="m" />
                </swl>
            </gauges>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="Kernel" value="2" comment="Wendland" />
            <parameter key="RheologyTreatment" value="2" comment="Single and multi-phase" />
            <parameter key="VelocityGradientType" value="2" comment="SPH" />
            <parameter key="ViscoTreatment" value="2" comment="Laminar (Morris)" />
            <parameter key="Visco" value="0.3" comment="Wall viscosity" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="1" comment="Molteni" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="RigidAlgorithm" value="1" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="RelaxationDt" value="0.2" comment="Viscous time-step limit h^2/(eta_max*0.2)" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="40" units_comment="seconds" />
            <parameter key="TimeOut" value="0.5" units_comment="seconds" />
            <parameter key="RhopOutMin" value="500" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="4000" units_comment="kg/m^3" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 100" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
