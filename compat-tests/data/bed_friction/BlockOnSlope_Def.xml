<?xml version="1.0" encoding="UTF-8" ?>
<!-- A rigid HBP slab on a 50 degree bed with Coulomb bed friction (rsph's <bedfriction>): the bed is drawn
     level and gravity tilted by 50 degrees, so the slab and the bed sit on the lattice. A rigid block with
     friction angle phi_b accelerates along the bed at g (sin 50 - tan phi_b cos 50): 2.22 m/s2 at 40 degrees;
     beyond 50 degrees it stays at rest. The angle is the ANGLE placeholder the test fills in. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="#9.81*sindg(50)" y="0" z="#-9.81*cosdg(50)" units_comment="m/s^2" />
            <rhop0 value="2600" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="1" />
            <speedsound value="100" auto="false" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.5">
                <pointmin x="-10" y="0" z="-10" />
                <pointmax x="110" y="0" z="20" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-5" y="-1" z="-3" />
                        <size x="110" y="2" z="3" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="5" y="-1" z="1" />
                        <size x="30" y="2" z="7" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <nnphases>
                <phase mkfluid="0">
                    <rhop value="2600" />
                    <csound value="100" />
                    <visco value="1" comment="mu_H/rho (m2/s)" />
                    <tau_yield value="100" comment="tau_y/rho: 260 kPa, above the 110 kPa shear the 40 degree bed puts on the slab, so it slides as a block (it creeps: Papanastasiou regularisation)" />
                    <HBP_m value="10" />
                    <HBP_n value="1" />
                    <phasetype value="0" />
                    <bedfriction angle="ANGLE" />
                </phase>
            </nnphases>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="RheologyTreatment" value="2" />
            <parameter key="VelocityGradientType" value="2" />
            <parameter key="ViscoTreatment" value="2" />
            <parameter key="Visco" value="0.3" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="1" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="RigidAlgorithm" value="1" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="RelaxationDt" value="1.6" comment="dt3 = CFL h^2/(1.6 eta) = 0.125 h^2/eta, Morris et al. stability bound for the explicit viscous term" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="2" />
            <parameter key="TimeOut" value="0.5" />
            <parameter key="RhopOutMin" value="500" />
            <parameter key="RhopOutMax" value="5000" />
        </parameters>
    </execution>
</case>
