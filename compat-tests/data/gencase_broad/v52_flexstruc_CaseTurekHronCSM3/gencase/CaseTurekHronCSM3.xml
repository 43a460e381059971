<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:18">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-2.0" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0.0" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="5" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="10" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.1" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.005" units_comment="metres (m)">
                <pointmin x="-0.1" y="0.0" z="-0.1" />
                <pointmax x="2.6" y="0.0" z="0.51" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawsphere radius="0.05">
                        <point x="0.2" y="0.0" z="0.2" />
                    </drawsphere>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.2" y="-0.01" z="0.19" />
                        <size x="0.4" y="0.02" z="0.02" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <flexstrucs>
                <flexstrucbody mkbound="1" mkclamp="0">
                    <density value="1000.0" comment="Mass density" units_comment="kg/m^3" />
                    <youngmod value="1.4e6" comment="Young Modulus" units_comment="Pa" />
                    <poissratio value="0.4" comment="Poisson ratio" />
                    <constitmodel value="1" comment="Constitutive model 1:Plane Strain (2D), 2:Plane Stress (2D), 3:St. Venant Kirchhoff (3D)" />
                    <hgfactor value="0.0" comment="Hourglass correction factor: keep as low as possible (default=0)" />
                </flexstrucbody>
            </flexstrucs>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="1" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="Visco" value="0.0" comment="Viscosity value" />
            <parameter key="CoefDtMin" value="0.001" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtAllParticles" value="1" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="5.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default - 100%" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default + 5%" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="699" nb="699" nbf="294" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0.15" y="0" z="0.15" />
                    <posmax x="0.6" y="0" z="0.25" />
                </positions>
                <fixed count="294" id="0-293" mkcount="1" mkvalues="10" />
                <moving count="405" id="294-698" mkcount="1" mkvalues="11" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="294" />
            <moving mkbound="1" mk="11" begin="294" count="405" refmotion="0" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-2" units_comment="m/s^2" />
            <cflnumber value="0.1" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.005" units_comment="metres (m)" />
            <h value="0.0070710678119" units_comment="metres (m)" />
            <b value="357142.85714" units_comment="Pascal (Pa)" />
            <massbound value="0.025" units_comment="kg" />
            <massfluid value="0.025" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1" />
    </execution>
</case>
