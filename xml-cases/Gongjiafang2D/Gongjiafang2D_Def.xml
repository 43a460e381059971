<?xml version="1.0" encoding="UTF-8" ?>
<!-- Gongjiafang landslide (Wu Gorge, Three Gorges Reservoir, 23 November 2008), 2D section across the river.
     Origin where the still water (z = 0, reservoir level about 172 m a.s.l.) meets the slide's ground; x towards
     the opposite (south) bank. River 100 m deep; the slide's slope 50 degrees up to z = 320 and 70 degrees above,
     its crest 510 m above the still water; flat river bed 374.85 m wide; opposite bank 45 degrees.
     The slide (346 m along the slope by 15.32 m across it, 5,300 m2) starts at rest 30.4 m up the slope.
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
            <speedsound value="300" auto="false" comment="About 10 times the shallow-water wave speed sqrt(g 100 m) = 31 m/s" units_comment="m/s" />
            <coefh value="1.0" comment="h = coefh*sqrt(2)*dp in 2D" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="8" units_comment="metres (m)">
                <pointmin x="-400" y="0" z="-132" />
                <pointmax x="800" y="0" z="560" />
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
                        <point x="#-337.6662+0.469846*Dp" y="-1" z="#510+0.171010*Dp" />
                        <point x="#-268.5119+0.439693*Dp" y="-1" z="#320+0.253857*Dp" />
                        <point x="#83.91+0.233154*Dp" y="-1" z="#-100+0.500000*Dp" />
                        <point x="#458.755-0.207107*Dp" y="-1" z="#-100+0.500000*Dp" />
                        <point x="#758.755-0.353553*Dp" y="-1" z="#200+0.353553*Dp" />
                        <extrude x="0" y="2" z="0" />
                    </drawextrude>
                    <shapeout file="hdp" />
                    <resetdraw />
                    <setactive drawpoints="1" drawshapes="0" />
                </list>
                <mainlist>
                    <runlist name="GeometryForNormals" />
                    <newvar Bn="#3*Dp" _rem="Wall thickness across each wall (its normal): 3 particles, beyond the kernel's 2h = 2.83 dp" />
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <!-- Water: the river below z = 0, 100 m deep, bed 374.85 m wide (46,680 m2) -->
                    <drawprism>
                        <point x="0" y="-1" z="0" />
                        <point x="83.9100" y="-1" z="-100" />
                        <point x="458.7550" y="-1" z="-100" />
                        <point x="558.7550" y="-1" z="0" />
                        <point x="0" y="1" z="0" />
                        <point x="83.9100" y="1" z="-100" />
                        <point x="458.7550" y="1" z="-100" />
                        <point x="558.7550" y="1" z="0" />
                    </drawprism>
                    <setmkfluid mk="1" />
                    <!-- Slide at rest: 346 m along the 50 degree slope by 15.318 m across it (5,300 m2), its lower front corner 30.4 m up the slope from the waterline -->
                    <drawprism>
                        <point x="-19.5407" y="-1" z="23.2878" />
                        <point x="-7.8065" y="-1" z="33.1339" />
                        <point x="-230.2110" y="-1" z="298.1853" />
                        <point x="-241.9453" y="-1" z="288.3391" />
                        <point x="-19.5407" y="1" z="23.2878" />
                        <point x="-7.8065" y="1" z="33.1339" />
                        <point x="-230.2110" y="1" z="298.1853" />
                        <point x="-241.9453" y="1" z="288.3391" />
                    </drawprism>
                    <setmkbound mk="0" />
                    <!-- Slide slope, 50 degrees (z = -1.19175 x), from below the river bed up to z = 320; Bn across it is Bn/sin 50 = 1.3054 Bn horizontally -->
                    <drawprism>
                        <point x="#83.9100+0.8391*Bn" y="-1" z="#-100-Bn" />
                        <point x="-268.5119" y="-1" z="320" />
                        <point x="#-268.5119-1.3054*Bn" y="-1" z="320" />
                        <point x="#83.9100+0.8391*Bn-1.3054*Bn" y="-1" z="#-100-Bn" />
                        <point x="#83.9100+0.8391*Bn" y="1" z="#-100-Bn" />
                        <point x="-268.5119" y="1" z="320" />
                        <point x="#-268.5119-1.3054*Bn" y="1" z="320" />
                        <point x="#83.9100+0.8391*Bn-1.3054*Bn" y="1" z="#-100-Bn" />
                    </drawprism>
                    <!-- Upper slope, 70 degrees, from z = 320 to the crest at z = 510; Bn across it is 1.0642 Bn horizontally -->
                    <drawprism>
                        <point x="-268.5119" y="-1" z="320" />
                        <point x="-337.6662" y="-1" z="510" />
                        <point x="#-337.6662-1.0642*Bn" y="-1" z="510" />
                        <point x="#-268.5119-1.0642*Bn" y="-1" z="320" />
                        <point x="-268.5119" y="1" z="320" />
                        <point x="-337.6662" y="1" z="510" />
                        <point x="#-337.6662-1.0642*Bn" y="1" z="510" />
                        <point x="#-268.5119-1.0642*Bn" y="1" z="320" />
                    </drawprism>
                    <!-- River bed at z = -100 from the slide slope's toe (x = 83.91) to the opposite bank's (x = 458.755) -->
                    <drawprism>
                        <point x="#83.9100-Bn" y="-1" z="-100" />
                        <point x="#458.7550+Bn" y="-1" z="-100" />
                        <point x="#458.7550+Bn" y="-1" z="#-100-Bn" />
                        <point x="#83.9100-Bn" y="-1" z="#-100-Bn" />
                        <point x="#83.9100-Bn" y="1" z="-100" />
                        <point x="#458.7550+Bn" y="1" z="-100" />
                        <point x="#458.7550+Bn" y="1" z="#-100-Bn" />
                        <point x="#83.9100-Bn" y="1" z="#-100-Bn" />
                    </drawprism>
                    <!-- Opposite bank, 45 degrees, from the bed up to z = 200; Bn across it is 1.4142 Bn horizontally -->
                    <drawprism>
                        <point x="#458.7550-Bn" y="-1" z="#-100-Bn" />
                        <point x="758.7550" y="-1" z="200" />
                        <point x="#758.7550+1.4142*Bn" y="-1" z="200" />
                        <point x="#458.7550-Bn+1.4142*Bn" y="-1" z="#-100-Bn" />
                        <point x="#458.7550-Bn" y="1" z="#-100-Bn" />
                        <point x="758.7550" y="1" z="200" />
                        <point x="#758.7550+1.4142*Bn" y="1" z="200" />
                        <point x="#458.7550-Bn+1.4142*Bn" y="1" z="#-100-Bn" />
                    </drawprism>
                    <shapeout file="Valley" />
                </mainlist>
            </commands>
        </geometry>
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
                    <csound value="300" units_comment="m/s" />
                    <visco value="1e-6" comment="Kinematic viscosity of water (m2/s)" />
                    <tau_yield value="0" />
                    <HBP_m value="0" />
                    <HBP_n value="1" />
                    <phasetype value="0" />
                </phase>
                <phase mkfluid="1">
                    <rhop value="2600" comment="Slide density (published)" />
                    <csound value="300" units_comment="m/s" />
                    <visco value="30.4615384615" comment="mu_H/rho = 79,200 Pa s / 2600 kg/m3 (m2/s): calibrated at dp 2 (and dp 4) so the slide's peak mean speed through the water inlet is near the video's 11.65 m/s (README)" />
                    <tau_yield value="40.52" comment="tau_y/rho = 105.4 kPa / 2600 kg/m3 (Pa m3/kg): half the Mohr-Coulomb 210.7 kPa (c = 0, phi = 40 deg, sigma = rho g 15.318 m cos 50), with which the slide does not move (README)" />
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
                <swl name="x260">
                    <pointdp coefdp="0.5" comment="Check points every dp/2" />
                    <point0 x="260" y="0" z="-99" units_comment="m" />
                    <point2 x="260" y="0" z="150" units_comment="m" />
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
            <parameter key="TimeMax" value="60" units_comment="seconds" />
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
