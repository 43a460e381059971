<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:03">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />%Not used for liquid-gas flows. Set in the properties section for each material.
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />%Not used for liquid-gas flows.
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />%Not used for liquid-gas flows. Set in the properties section for each material.
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />%Not used for liquid-gas flows.
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />%Not used for liquid-gas flows.
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />%Not used for liquid-gas flows. Set in the properties section for each material.
            <coefh value="0.91924" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.1" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.002" units_comment="metres (m)">
                <pointmin x="-1" y="0" z="-1" />
                <pointmax x="1" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="-0.45" y="-0.1" z="0" />
                        <size x="0.9" y="0.2" z="0.508" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="0" y="0" z="0.02">
                        <modefill>void</modefill>
                        <point x="-0.45" y="-0.1" z="0" />
                        <size x="0.9" y="0.2" z="0.093" />
                    </fillbox>
                    <shapeout file="" />
                    <setmkfluid mk="1" />
                    <fillbox x="0" y="0" z="0.2">
                        <modefill>void</modefill>
                        <point x="-0.45" y="-0.1" z="0.092" />
                        <size x="0.9" y="0.2" z="0.416" />
                    </fillbox>
                    <_setmkbound mk="1" />
                    <_drawpoint x="0" y="0" z="0.093" />
                    <setmkbound mk="2" />
                    <drawpoint x="-0.55" y="0" z="-0.12" />
                    <drawpoint x="0.55" y="0" z="0.62" />
                </mainlist>
            </commands>
        </geometry>
        <properties>%Material properties for liquid-gas flows are set here.
            <links>
                <link mkbound="0,1,2" property="water" />
                <link mkfluid="0" property="water" />
                <link mkfluid="1" property="air" />
            </links>
            <property name="water">
                <rhop0 value="1000" />
                <gamma value="7" />
                <cs0 value="20" />
                <visco value="0.01" />
                <phasetype value="0" />
            </property>
            <property name="air">
                <rhop0 value="1.18" />
                <gamma value="1.4" />
                <cs0 value="150" />
                <visco value="0.01" />
                <phasetype value="1" />
            </property>
        </properties>
    </casedef>
    <execution>
        <special>
            <accinputs>
                <accinput>
                    <mkfluid value="0" comment="Mk-Fluid of selected particles" />
                    <acccentre x="0.45" y="0" z="0" comment="Center of acceleration" units_comment="metres (m)" />
                    <globalgravity value="0" comment="Global gravity enabled (1) or disabled (0)" />
                    <datafile value="CaseSloshingAcc_LiquidGas_Data.csv" comment="File with acceleration data" />
                </accinput>
            </accinputs>
        </special>
        <parameters>
            <parameter key="PosDouble" value="1" comment="**DEPRECATED** Precision in particle interaction 0:Simple, 1:Double, 2:Uses and saves double (default=0)" />
            <parameter key="FlowType" value="2" comment="Select Single-phase (1) or multi-phase flow(2)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.0" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="1" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="1" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="1.5" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="MPCoefficient" value="0.1" comment="Colagrossi and Landrini multiphase coefficient." />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM (default=1)" />
            <parameter key="#FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="#CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0.00001" comment="Initial time step (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0.0000001" comment="Minimum time step (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="#DtFixed" value="DtFixed.dat" comment="Dt values are loaded from file (default=disabled)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="8.35" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="IncZ" value="0" comment="**DEPRECATED** Increase of Z+" units_comment="decimal" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="0" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="115007" nb="1410" nbf="1410" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.55" y="0" z="-0.12" />
                    <posmax x="0.55" y="0" z="0.62" />
                </positions>
                <fixed count="1410" id="0-1409" mkcount="2" mkvalues="10,12" />
                <fluid count="113597" id="1410-115006" mkcount="2" mkvalues="1-2" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="1408" property="water" />
            <fixed mkbound="2" mk="12" begin="1408" count="2" property="water" />
            <fluid mkfluid="0" mk="1" begin="1410" count="20654" property="water" />
            <fluid mkfluid="1" mk="2" begin="22064" count="92943" property="air" />
            <properties>
                <links>
                    <link mk="1,10,12" property="water" />
                    <link mk="2" property="air" />
                </links>
                <property name="water">
                    <rhop0 value="1000" />
                    <gamma value="7" />
                    <cs0 value="20" />
                    <visco value="0.01" />
                    <phasetype value="0" />
                </property>
                <property name="air">
                    <rhop0 value="1.18" />
                    <gamma value="1.4" />
                    <cs0 value="150" />
                    <visco value="0.01" />
                    <phasetype value="1" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.1" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.002" units_comment="metres (m)" />
            <h value="0.0026000033502" units_comment="metres (m)" />
            <b value="283649.14286" units_comment="Pascal (Pa)" />
            <massbound value="0.004" units_comment="kg" />
            <massfluid value="0.004" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseSloshingAcc_LiquidGas__Dp.vtk" mk="10" mkbound="0" />
        </vtkout>
    </execution>
</case>
